"""MurmurHash3_x86_32 (Austin Appleby's public-domain smhasher), the hash Cryptomatte names
its ids by, in plain Python for the tests: an anchor independent of Blender's manifest and of
addon/maths/cryptomatte.py (which reads ids, never hashes names)."""

import struct

C1, C2 = 0xCC9E2D51, 0x1B873593
MASK = 0xFFFFFFFF


def _rotl(x, r):
    return ((x << r) | (x >> (32 - r))) & MASK


def murmur3_32(data: bytes, seed: int = 0) -> int:
    h = seed
    blocks = len(data) // 4
    for (k,) in struct.iter_unpack("<I", data[:4 * blocks]):
        k = _rotl(k * C1 & MASK, 15) * C2 & MASK
        h = (_rotl(h ^ k, 13) * 5 + 0xE6546B64) & MASK
    tail, k = data[4 * blocks:], 0
    for index in reversed(range(len(tail))):
        k = (k << 8) | tail[index]
    if tail:
        h ^= _rotl(k * C1 & MASK, 15) * C2 & MASK
    h ^= len(data)
    h = (h ^ (h >> 16)) * 0x85EBCA6B & MASK
    h = (h ^ (h >> 13)) * 0xC2B2AE35 & MASK
    return h ^ (h >> 16)


def name_hash(name: str) -> int:
    """Cryptomatte's hash of a name: MurmurHash3_x86_32 of its UTF-8 bytes, seed 0."""
    return murmur3_32(name.encode("utf-8"))


def float_id(name: str) -> float:
    """The specification's float id of a name, written out as its reference code does."""
    hash_ = name_hash(name)
    mantissa = hash_ & ((1 << 23) - 1)
    exponent = min(max((hash_ >> 23) & 0xFF, 1), 254)
    sign = hash_ >> 31
    return struct.unpack("<f", struct.pack("<I", (sign << 31) | (exponent << 23) | mantissa))[0]
