#!/usr/bin/env python3
# Writes the seeds of fuzz_pipeline into corpus/pipeline/ (the byte layout is described at the top of
# fuzz_pipeline.cpp). Run from this directory: python3 make_pipeline_seeds.py
import os
os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus", "pipeline"))
import struct, random
random.seed(7)
def header(mode=0, normals=False, noscreen=False, free3d=False, norot=False, synth=False, bad=False,
           shape=0, planar=False, collinear=False, repeats=False, unoriented=False, n=289,
           scale_byte=128, offset_byte=0, amp=32, pw=127, nr=0, epd=0, er=0, mr=0, a=0, b=128, noise=0,
           spacing=0, lines1=0, lines2=0, iters=0, badsel=0,
           repeat=False, cancel_det=False, cancel_enh=False, calls=0):
    h0 = mode | (4 if normals else 0) | (8 if noscreen else 0) | (16 if free3d else 0) | (32 if norot else 0) | (64 if synth else 0) | (128 if bad else 0)
    h18 = iters | (16 if repeat else 0) | (32 if cancel_det else 0) | (64 if cancel_enh else 0)
    h1 = shape | (16 if planar else 0) | (32 if collinear else 0) | (64 if repeats else 0) | (128 if unoriented else 0)
    return bytes([h0, h1, n & 255, n >> 8, scale_byte, offset_byte, amp & 255, pw, nr, epd, er, mr, a & 255, b, noise, spacing, lines1, lines2, h18, badsel, calls])
def body(n, normals, jitter=0, raw=False):
    out = bytearray()
    for k in range(n):
        if raw:
            out += bytes(random.randrange(256) for _ in range(6))
        else:
            out += bytes(random.randrange(256) if jitter else 0 for _ in range(3)) + bytes(3)
    if normals:
        out += bytes((random.randrange(256) if (jitter or raw) else 0) for _ in range(3 * n))
    return bytes(out)
def synth_line():
    out = bytes([3])  # 5 nodes, ridge, open
    for k in range(5):
        out += struct.pack("bbbbbb", -16 + 8 * k, 0, 8, 0, 0, 100)
    return out
def box_edge():
    out = bytes([5 | 32])  # 7 nodes, ridge, open, inserted
    for k in range(7):
        out += struct.pack("bbbbbb", -24 + 8 * k, -28, -28, 0, -100, -100)
    return out
seeds = {
 "crease_ridge_normals_conformal": header(normals=True, shape=1, a=-32) + body(289, True),
 "crease_valley_sharpen": header(mode=1, normals=True, shape=1, a=24, b=128) + body(289, True),
 "smooth_ridge_noise_adaptive": header(mode=3, normals=True, unoriented=True, shape=2, n=256, a=-64, b=40, noise=60) + body(256, True, jitter=1),
 "box_cad_normals": header(mode=2, normals=True, synth=True, shape=3, n=294, b=0) + body(294, True) + box_edge(),
 "box_sharpen_free3d": header(mode=1, shape=3, n=216, free3d=True, norot=True) + body(216, False),
 "sphere": header(shape=4, n=200, b=0) + body(200, False),
 "ellipsoid": header(shape=4, n=200, b=128) + body(200, False),
 "raw_random": header(normals=True, n=60) + body(60, True, raw=True),
 "crease_far_offset_tiny_scale": header(normals=True, shape=1, a=-32, scale_byte=108, offset_byte=128 | 20) + body(289, True),
 "crease_synthetic_line": header(normals=True, shape=1, synth=True, a=-32, n=121) + body(121, True) + synth_line(),
 "crease_repeated_detection": header(normals=True, shape=1, a=-32, n=100, repeat=True) + body(100, True),
 "crease_cancel_detection": header(normals=True, shape=1, a=-32, n=100, cancel_det=True, calls=40) + body(100, True),
 "crease_cancel_enhancement": header(normals=True, shape=1, a=-32, n=144, cancel_enh=True, calls=1) + body(144, True),
 "bad_position_weight": header(normals=True, shape=1, bad=True, badsel=56, a=-32, n=100) + body(100, True),
}
for name, data in seeds.items():
    open(name, "wb").write(data)
