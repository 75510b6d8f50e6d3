# Renders a dump CSV of test_detect_ridge_valley_points (x,y,z,kind,epd,value) as a top view PNG.
import csv, math, struct, zlib, sys
def write_png(path, w, h, pix):
    raw=b''.join(b'\x00'+bytes(pix[y*w*3:(y+1)*w*3]) for y in range(h))
    def chunk(t,d): return struct.pack('>I',len(d))+t+d+struct.pack('>I',zlib.crc32(t+d)&0xffffffff)
    open(path,'wb').write(b'\x89PNG\r\n\x1a\n'+chunk(b'IHDR',struct.pack('>IIBBBBB',w,h,8,2,0,0,0))+chunk(b'IDAT',zlib.compress(raw,9))+chunk(b'IEND',b''))
name, out = sys.argv[1], sys.argv[2]
lines = [float(v) for v in sys.argv[3].split(',')] if len(sys.argv) > 3 and sys.argv[3] else []
mode = sys.argv[4] if len(sys.argv) > 4 else 'epd'
rows=[r for r in csv.reader(open(name))]
P=[(float(r[0]),float(r[1]),float(r[2]),int(r[3]),float(r[4]),float(r[5])) for r in rows]
xs=[p[0] for p in P]; ys=[p[1] for p in P]
x0,x1,y0,y1=min(xs),max(xs),min(ys),max(ys)
W=1400; sc=(W-40)/(x1-x0); H=int((y1-y0)*sc)+40
pix=[255]*(W*H*3)
def put(x,y,c,rad=0):
    i=int(20+(x-x0)*sc); j=int(H-20-(y-y0)*sc)
    for dj in range(-rad,rad+1):
        for di in range(-rad,rad+1):
            if di*di+dj*dj<=rad*rad+rad and 0<=i+di<W and 0<=j+dj<H:
                k=((j+dj)*W+i+di)*3; pix[k:k+3]=c
rho = float(sys.argv[5]) if len(sys.argv) > 5 else 0.045
for p in P:
    if p[3]!=0: continue
    if mode=='epd':   # heat map of the EPD: dark = small distance, light = large, pale blue = no peak
        e=p[4]
        if math.isinf(e) or e>1e300: c=(215,225,240)
        else:
            t=min(1.,e/(8*rho)); g=int(60+180*t); c=(g,g,g)
    else:
        c=(190,190,190)
    put(p[0],p[1],c,1)
for xl in lines:
    for k in range(2000):
        put(xl,y0+(y1-y0)*k/1999,(0,170,0),0)
for p in P:
    if p[3]==1: put(p[0],p[1],(220,0,0),2)
    if p[3]==2: put(p[0],p[1],(0,60,230),2)
write_png(out,W,H,pix)
print(out,W,H)
