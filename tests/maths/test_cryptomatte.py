"""Tests for addon/maths/cryptomatte.py (bpy-free): the ids of a manifest, a layer's ranks, each
pixel's dominant id and its region label. The hashes are anchored twice: the MurmurHash3 of
cryptomatte_reference.py (written from smhasher) against smhasher's published values and
against manifests Blender 5.0.1 wrote (tests/test_legibility.py checks the same on every
Blender's own renders)."""

import json
import struct

import numpy as np
import pytest

import cryptomatte_reference as reference

from shading_lab.addon.maths import cryptomatte

# From the header of an EEVEE render of tests/test_legibility.py's two planes (Blender 5.0.1).
BLENDER_MANIFESTS = {"Orange plane": "94ad5518", "Green plane": "0dd010fd", "Orange": "619ec353",
                     "Green": "7c9b6ddb"}
# mmh3's documented hash("foo") (-156908512 as signed) and the smhasher value of "hello".
PUBLISHED_HASHES = {"foo": 0xF6A5C420, "hello": 0x248BFA47, "": 0}
# Names whose hash has exponent bits 0 and 255: the float conversion must move them.
EXPONENT_0, EXPONENT_255 = "Object 282", "Object 503"


@pytest.mark.parametrize("name, hex_hash", sorted(BLENDER_MANIFESTS.items()))
def test_reference_hash_is_blenders_manifest_hash(name, hex_hash):
    assert reference.name_hash(name) == int(hex_hash, 16)


@pytest.mark.parametrize("name, value", sorted(PUBLISHED_HASHES.items()))
def test_reference_hash_matches_published_values(name, value):
    assert reference.murmur3_32(name.encode()) == value


def float_bits(value):
    return struct.unpack("<I", struct.pack("<f", value))[0]


def test_manifest_ids_are_the_specifications_float_ids():
    names = [*BLENDER_MANIFESTS, EXPONENT_0, EXPONENT_255, "Matériau ünicode", *(f"Object {i}" for i in range(50))]
    manifest = json.dumps({name: f"{reference.name_hash(name):08x}" for name in names})
    ids = cryptomatte.manifest_ids(manifest)
    assert ids == {name: float_bits(reference.float_id(name)) for name in names}
    for name in (EXPONENT_0, EXPONENT_255):
        assert ids[name] != reference.name_hash(name)  # moved: no denormal, infinity or NaN
        assert np.isfinite(np.array(ids[name], np.uint32).view(np.float32))
        assert np.array(ids[name], np.uint32).view(np.float32) != 0
    assert ids["Orange"] == reference.name_hash("Orange")  # an exponent in range is kept
    # Converted ids are converted again to themselves (a manifest may hold either).
    np.testing.assert_array_equal(cryptomatte.float_id_bits(list(ids.values())), list(ids.values()))


@pytest.mark.parametrize("manifest", ['["Orange"]', '{"Orange": 7}'])
def test_a_manifest_that_is_not_names_to_hex_is_refused(manifest):
    with pytest.raises(ValueError, match=r"manifest='.*': expected a JSON object of name to hex hash"):
        cryptomatte.manifest_ids(manifest)


def test_rank_channels_pairs_id_and_coverage_rank_0_first():
    names = [f"ViewLayer.CryptoObject{level:02d}.{c}" for level in (1, 0) for c in "abgr"]
    names += ["ViewLayer.Combined.R", "ViewLayer.CryptoMaterial00.r", "ViewLayer.CryptoMaterial00.g",
              "Other.CryptoObject00.R", "Other.CryptoObject00.G"]
    assert cryptomatte.rank_channels(names, "ViewLayer.CryptoObject") == [
        ("ViewLayer.CryptoObject00.r", "ViewLayer.CryptoObject00.g"),
        ("ViewLayer.CryptoObject00.b", "ViewLayer.CryptoObject00.a"),
        ("ViewLayer.CryptoObject01.r", "ViewLayer.CryptoObject01.g"),
        ("ViewLayer.CryptoObject01.b", "ViewLayer.CryptoObject01.a")]
    assert cryptomatte.rank_channels(names, "Other.CryptoObject") == [("Other.CryptoObject00.R",
                                                                         "Other.CryptoObject00.G")]
    assert cryptomatte.rank_channels(names, "ViewLayer.CryptoAsset") == []


def test_each_pixel_belongs_to_its_id_of_most_coverage():
    a, b, c = (np.array(reference.float_id(name), np.float32) for name in ("A", "B", "C"))
    zero = np.float32(0)
    # Pixels: A alone; an edge 0.7 B / 0.3 A with A listed first (unsorted ranks); C at 0.4 with
    # two lesser names; a tie between A and B (the first rank wins); the background (no coverage).
    ids = [np.array([[a, a, c, a, zero]]), np.array([[zero, b, a, b, zero]]), np.array([[zero, zero, b, zero, zero]])]
    coverages = [np.array([[1.0, 0.3, 0.4, 0.5, 0.0]]), np.array([[0.0, 0.7, 0.35, 0.5, 0.0]]),
                 np.array([[0.0, 0.0, 0.25, 0.0, 0.0]])]
    dominant, coverage = cryptomatte.dominant_ids(ids, coverages)
    expected_ids = np.array([[a, b, c, a, zero]]).view(np.uint32)
    np.testing.assert_array_equal(dominant, expected_ids)
    np.testing.assert_array_equal(coverage, np.float32([[1.0, 0.7, 0.4, 0.5, 0.0]]))
    labels = cryptomatte.label_map(dominant, coverage, {int(a.view(np.uint32)): 3, int(b.view(np.uint32)): 5})
    np.testing.assert_array_equal(labels, [[3, 5, 0, 3, 0]])  # C is no region; the background neither
    assert labels.dtype == np.int64
    np.testing.assert_array_equal(cryptomatte.label_map(dominant, coverage, {}), np.zeros((1, 5)))
