#!/usr/bin/env python3
"""Writes the two 512 x 512 maps whose import time docs/performance.md reports.

usage: scripts/gen-import-maps.py DIR
  DIR/building.map   Moving AI: a 16 x 16 grid of 31 x 31 rooms with 4-cell doors, 3000 random
                     1-3 cell boxes (trees), inside a wall frame
  DIR/slam.yaml/.pgm ROS map_server: 0.05 m pixels, a 20 m building of 2.5 m rooms with 3-pixel walls
                     and 0.9 m doors, unknown outside, 4000 noise pixels (70% occupied, 30% unknown)
Deterministic (fixed seeds).
"""
import os
import random
import sys


def building(path):
    random.seed(5)
    W = H = 512
    g = [['.'] * W for _ in range(H)]
    for i in range(W):
        g[0][i] = g[H - 1][i] = '@'
    for j in range(H):
        g[j][0] = g[j][W - 1] = '@'
    for x in range(32, W - 1, 32):
        for y in range(1, H - 1):
            g[y][x] = '@'
    for y in range(32, H - 1, 32):
        for x in range(1, W - 1):
            g[y][x] = '@'
    for x in range(32, W - 1, 32):
        for y in range(0, H, 32):
            for d in range(12, 16):
                if 0 < y + d < H - 1:
                    g[y + d][x] = '.'
    for y in range(32, H - 1, 32):
        for x in range(0, W, 32):
            for d in range(12, 16):
                if 0 < x + d < W - 1:
                    g[y][x + d] = '.'
    for _ in range(3000):
        x = random.randrange(1, W - 3)
        y = random.randrange(1, H - 3)
        w = random.randrange(1, 4)
        h = random.randrange(1, 4)
        for a in range(w):
            for b in range(h):
                g[y + b][x + a] = 'T'
    with open(path, 'w') as f:
        f.write("type octile\nheight %d\nwidth %d\nmap\n" % (H, W) + "\n".join("".join(r) for r in g) + "\n")


def slam(folder):
    random.seed(3)
    W = H = 512
    px = [[254] * W for _ in range(H)]
    for y in range(H):
        for x in range(W):
            if not (50 <= x < 450 and 50 <= y < 450):
                px[y][x] = 205
    for k in range(50, 451, 50):
        for t in range(3):
            for y in range(50, 451):
                if y % 50 not in range(20, 38):
                    px[y][min(k + t, W - 1)] = 0
            for x in range(50, 451):
                if x % 50 not in range(20, 38):
                    px[min(k + t, H - 1)][x] = 0
    for _ in range(4000):
        x = random.randrange(50, 450)
        y = random.randrange(50, 450)
        px[y][x] = 0 if random.random() < 0.7 else 205
    with open(os.path.join(folder, 'slam.pgm'), 'wb') as f:
        f.write(b"P5\n%d %d\n255\n" % (W, H) + bytes(v for r in px for v in r))
    with open(os.path.join(folder, 'slam.yaml'), 'w') as f:
        f.write("image: slam.pgm\nresolution: 0.05\norigin: [-12.8, -12.8, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n")


if __name__ == '__main__':
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    os.makedirs(sys.argv[1], exist_ok=True)
    building(os.path.join(sys.argv[1], 'building.map'))
    slam(sys.argv[1])
