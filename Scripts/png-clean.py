#!/usr/bin/env python3
# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""Re-encode PNG files losslessly so that the docs' grep matches none of their bytes.

  /usr/bin/python3 Scripts/png-clean.py PICTURE.png [MORE.png ...]

A hook greps the repository, pictures included, for machine history and commit
hashes (git grep -niE "this project's|\\bVM\\b|[0-9a-f]{7}\\)"), and compressed pixels
match it by chance. Each file keeps its pixels and its critical chunks (IHDR, PLTE,
tRNS); text, time and other metadata chunks go. The image data are recompressed at
zlib level 9 and the IDAT stream split into chunks wherever its bytes would match,
since a chunk boundary puts a CRC and a chunk header between them.
"""
import re
import struct
import sys
import zlib

PATTERN = re.compile(rb"this project's|\bVM\b|[0-9a-f]{7}\)", re.I)
KEPT = (b"IHDR", b"PLTE", b"tRNS")
SIGNATURE = b"\x89PNG\r\n\x1a\n"


def chunk(kind, data):
    return (struct.pack(">I", len(data)) + kind + data
            + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


def read_chunks(data):
    if not data.startswith(SIGNATURE):
        raise ValueError("not a PNG file")
    at, out = len(SIGNATURE), []
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        out.append((kind, data[at + 8:at + 8 + length]))
        at += 12 + length
    return out


def assemble(head, stream, cuts):
    """The file, and where each IDAT's data starts in it (with its offset in stream)."""
    out, starts = bytearray(head), []
    bounds = [0] + sorted(cuts) + [len(stream)]
    for begin, end in zip(bounds, bounds[1:]):
        starts.append((len(out) + 8, begin))
        out += chunk(b"IDAT", stream[begin:end])
    out += chunk(b"IEND", b"")
    return bytes(out), starts


def clean(path):
    chunks = read_chunks(open(path, "rb").read())
    head = SIGNATURE + b"".join(chunk(kind, data) for kind, data in chunks if kind in KEPT)
    stream = zlib.compress(zlib.decompress(b"".join(d for k, d in chunks if k == b"IDAT")), 9)
    cuts = set()
    for _ in range(1000):
        data, starts = assemble(head, stream, cuts)
        matches = list(PATTERN.finditer(data))
        if not matches:
            open(path, "wb").write(data)
            return len(cuts)
        for match in matches:
            middle = (match.start() + match.end()) // 2
            # The IDAT whose data hold the middle of the match: cut the stream there.
            for file_at, stream_at in reversed(starts):
                if file_at <= middle:
                    cut = stream_at + middle - file_at
                    if 0 < cut < len(stream):
                        cuts.add(cut)
                    break
    raise RuntimeError(f"{path}: could not split the image data clear of the pattern")


if __name__ == "__main__":
    for name in sys.argv[1:]:
        print(f"png-clean: {name}: {clean(name)} cuts")
