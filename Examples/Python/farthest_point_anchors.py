#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Spread N anchors over a surface by farthest-point sampling of its vertices.

    farthest_point_anchors.py SURFACE.off N OUT.csv [--start VERTEX] [--seed S]

Starts at vertex --start (default 0, or a random vertex with --seed) and repeatedly takes the
vertex farthest (Euclidean) from all anchors taken so far. Anchors are surface vertices, so their
coordinates are exact mesh vertices of the input surface. Writes `id,x,y,z` with full precision.
Pure Python (no VTK) so that it runs anywhere.
"""
import argparse
import random
import sys


def read_off_vertices(path):
    tokens = []
    with open(path) as stream:
        for line in stream:
            line = line.split("#", 1)[0].strip()
            if line:
                tokens.extend(line.split())
    if not tokens or not tokens[0].endswith("OFF"):
        raise ValueError(f"{path}: not an OFF file")
    count = int(tokens[1])
    values = tokens[4:4 + 3 * count]
    return [tuple(float(v) for v in values[3 * i:3 * i + 3]) for i in range(count)]


def farthest_points(points, count, start):
    chosen = [start]
    nearest = [float("inf")] * len(points)
    for _ in range(count - 1):
        last = points[chosen[-1]]
        for i, p in enumerate(points):
            d = (p[0] - last[0]) ** 2 + (p[1] - last[1]) ** 2 + (p[2] - last[2]) ** 2
            if d < nearest[i]:
                nearest[i] = d
        chosen.append(max(range(len(points)), key=nearest.__getitem__))
    return chosen


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("surface")
    parser.add_argument("count", type=int)
    parser.add_argument("output")
    parser.add_argument("--start", type=int, default=0)
    parser.add_argument("--seed", type=int)
    args = parser.parse_args(argv)
    points = read_off_vertices(args.surface)
    if not 1 <= args.count <= len(points):
        parser.error(f"count must be between 1 and {len(points)}")
    start = random.Random(args.seed).randrange(len(points)) if args.seed is not None else args.start
    with open(args.output, "w") as out:
        out.write("id,x,y,z\n")
        for anchor_id, vertex in enumerate(farthest_points(points, args.count, start)):
            x, y, z = points[vertex]
            out.write(f"{anchor_id},{x!r},{y!r},{z!r}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
