"""Writes the seed corpus of FuzzTangentSpace (small meshes in its byte format)."""
import os
import sys

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "corpus")
os.makedirs(out, exist_ok=True)


def value(v, kind=5):
    return bytes([kind, max(0, min(255, int(round(v * 16 + 128))))])


def grid(n, flags, special=None, mirror=False):
    b = bytearray([flags, n * n - 1])
    for j in range(n):
        for i in range(n):
            k = j * n + i
            x, y = i - n / 2, j - n / 2
            kinds = [5, 5, 5] if special is None or k != special[0] else [special[1]] * 3
            b += value(x, kinds[0]) + value(y, kinds[1]) + value(0, kinds[2])
            u = (n / 2 - abs(x)) if mirror else x
            b += value(u / 2) + value(y / 2)
            b += value(0) + value(0) + value(1)
    cells = [(j * n + i, j * n + i + 1, (j + 1) * n + i + 1) for j in range(n - 1) for i in range(n - 1)]
    b.append(len(cells))
    for c in cells:
        b += bytes([0]) + bytes(c)
    b.append(2)  # angle weighting
    return bytes(b)


seeds = {
    "plane": grid(4, 0b011000),
    "plane-normals-double": grid(4, 0b011101),
    "mirrored": grid(5, 0b011000, mirror=True),
    "nan-point": grid(4, 0b011000, special=(5, 0)),
    "huge": grid(4, 0b011001, special=(6, 2)),
    "tiny": grid(3, 0b111001, special=(2, 3)),
}
for name, data in seeds.items():
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)
print("wrote %d seeds to %s" % (len(seeds), out))
