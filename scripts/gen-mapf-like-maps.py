#!/usr/bin/env python3
"""Writes the Moving AI maps of docs/performance.md's fifth round: nine after the
MAPF benchmark's families, and a 256 m city.

usage: scripts/gen-mapf-like-maps.py DIR
  DIR/random-32-32-20.map, random-64-64-10.map   cells blocked at random (20%, 10%)
  DIR/room-32-32-4.map, room-64-64-8.map          a grid of 3 x 3 (7 x 7) rooms, most walls with a door
  DIR/maze-32-32-2.map, maze-128-128-10.map       a depth-first maze, corridors 2 (10) cells wide
  DIR/warehouse-10-20-10-2-1.map                  161 x 63: 10 rows of ten 10 x 2 shelves
  DIR/den-like-caves.map                          80 x 65 caves (cellular automaton)
  DIR/empty-8-8.map                               an empty 8 x 8 room
  DIR/city/city-256.map                           256 x 256: 1-3 buildings per 16-cell block, 40 tree clumps
Deterministic (fixed seeds). Import each with `deixis import movingai M.map --pairs 6
--out ENVS/M.yaml` (the city with --pairs 4, into another folder) and sweep them.
"""
import os
import random
import sys


def write(path, g):
    with open(path, 'w') as f:
        f.write(f"type octile\nheight {len(g)}\nwidth {len(g[0])}\nmap\n")
        for row in g:
            f.write(''.join(row) + '\n')


def scattered(w, h, p, seed):
    r = random.Random(seed)
    return [['@' if r.random() < p else '.' for _ in range(w)] for _ in range(h)]


def rooms(w, h, size, seed):
    r = random.Random(seed)
    g = [['.'] * w for _ in range(h)]
    for y in range(h):
        for x in range(w):
            if y % (size + 1) == size or x % (size + 1) == size:
                g[y][x] = '@'
    for y in range(0, h, size + 1):
        for x in range(0, w, size + 1):
            if x + size < w and r.random() < 0.8:
                g[min(h - 1, y + r.randrange(size))][x + size] = '.'
            if y + size < h and r.random() < 0.8:
                g[y + size][min(w - 1, x + r.randrange(size))] = '.'
    return g


def maze(w, h, width, seed):
    r = random.Random(seed)
    step = width + 1
    nx, ny = w // step, h // step
    g = [['@'] * w for _ in range(h)]

    def carve(cx, cy):
        for dy in range(width):
            for dx in range(width):
                g[cy * step + dy][cx * step + dx] = '.'

    seen = {(0, 0)}
    stack = [(0, 0)]
    carve(0, 0)
    while stack:
        cx, cy = stack[-1]
        nb = [(cx + a, cy + b, a, b) for a, b in ((1, 0), (-1, 0), (0, 1), (0, -1))
              if 0 <= cx + a < nx and 0 <= cy + b < ny and (cx + a, cy + b) not in seen]
        if not nb:
            stack.pop()
            continue
        x2, y2, a, b = r.choice(nb)
        seen.add((x2, y2))
        carve(x2, y2)
        for k in range(width):  # the wall between the two cells
            if a == 1:
                g[cy * step + k][cx * step + width] = '.'
            if a == -1:
                g[cy * step + k][x2 * step + width] = '.'
            if b == 1:
                g[cy * step + width][cx * step + k] = '.'
            if b == -1:
                g[y2 * step + width][cx * step + k] = '.'
        stack.append((x2, y2))
    return g


def warehouse():
    w, h = 161, 63
    g = [['.'] * w for _ in range(h)]
    for row in range(10):
        y = 6 + row * 5
        for shelf in range(10):
            for x in range(12 + shelf * 14, 22 + shelf * 14):
                for dy in range(2):
                    if y + dy < h and x < w:
                        g[y + dy][x] = '@'
    return g


def caves(w, h, seed):
    r = random.Random(seed)
    g = [[r.random() < 0.45 for _ in range(w)] for _ in range(h)]
    for _ in range(5):
        n = [[False] * w for _ in range(h)]
        for y in range(h):
            for x in range(w):
                walls = sum(1 for dy in (-1, 0, 1) for dx in (-1, 0, 1)
                            if not (0 <= y + dy < h and 0 <= x + dx < w) or g[y + dy][x + dx])
                n[y][x] = walls >= 5
        g = n
    return [['@' if v else '.' for v in row] for row in g]


def city(seed):
    r = random.Random(seed)
    w = h = 256
    g = [['.'] * w for _ in range(h)]
    for by in range(4, h - 8, 16):
        for bx in range(4, w - 8, 16):
            for _ in range(r.randint(1, 3)):
                bw, bh = r.randint(3, 10), r.randint(3, 10)
                x = bx + r.randint(0, 12 - min(bw, 12))
                y = by + r.randint(0, 12 - min(bh, 12))
                for yy in range(y, min(h, y + bh)):
                    for xx in range(x, min(w, x + bw)):
                        g[yy][xx] = '@'
    for _ in range(40):
        cx, cy = r.randrange(w), r.randrange(h)
        for yy in range(cy - 2, cy + 3):
            for xx in range(cx - 2, cx + 3):
                if 0 <= yy < h and 0 <= xx < w and r.random() < 0.7:
                    g[yy][xx] = 'T'
    return g


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    d = sys.argv[1]
    os.makedirs(os.path.join(d, 'city'), exist_ok=True)
    write(os.path.join(d, 'random-32-32-20.map'), scattered(32, 32, 0.2, 1))
    write(os.path.join(d, 'random-64-64-10.map'), scattered(64, 64, 0.1, 2))
    write(os.path.join(d, 'room-32-32-4.map'), rooms(32, 32, 3, 3))
    write(os.path.join(d, 'room-64-64-8.map'), rooms(64, 64, 7, 4))
    write(os.path.join(d, 'maze-32-32-2.map'), maze(32, 32, 2, 5))
    write(os.path.join(d, 'maze-128-128-10.map'), maze(128, 128, 10, 6))
    write(os.path.join(d, 'warehouse-10-20-10-2-1.map'), warehouse())
    write(os.path.join(d, 'den-like-caves.map'), caves(80, 65, 8))
    write(os.path.join(d, 'empty-8-8.map'), [['.'] * 8 for _ in range(8)])
    write(os.path.join(d, 'city', 'city-256.map'), city(11))


if __name__ == '__main__':
    main()
