"""The batch check's arguments without Blender (addon/batch/arguments.py, subcommand `check`):
defaults equal to api.legibility_report's, parsed lists, refused values (exit 2)."""

import pytest

from shading_lab.addon.batch import arguments
from shading_lab.addon.maths import legibility


def parse(*argv):
    top, _render = arguments.build_parser()
    return top.parse_args(["check", *argv])


def test_defaults_are_the_api_defaults():
    args = parse("--blend", "scene.blend")
    assert (args.out, args.json, args.fixes, args.frames, args.scene) == (".", False, False, None, None)
    assert args.deficiencies == ("PROTAN", "DEUTAN", "TRITAN")
    assert (args.severity, args.method, args.by) == (1.0, "AUTO", "MATERIAL")
    assert (args.min_pixels, args.threshold, args.distinct_at) == (
        legibility.DEFAULT_MIN_PIXELS, legibility.CONFUSABLE_DELTA_E, legibility.DISTINCT_DELTA_E)


def test_options_are_parsed():
    args = parse("--blend", "s.blend", "--frames", "1,4-5", "--out", "o", "--json", "--fixes", "--deficiencies",
                 "DEUTAN, TRITAN", "--by", "OBJECT", "--min-pixels", "9", "--threshold", "4", "--distinct-at", "12")
    assert (args.frames, args.out, args.json, args.fixes) == ("1,4,5", "o", True, True)
    assert args.deficiencies == ("DEUTAN", "TRITAN")
    assert (args.by, args.min_pixels, args.threshold, args.distinct_at) == ("OBJECT", 9, 4.0, 12.0)


@pytest.mark.parametrize("argv, message", [
    ([], "--blend"),
    (["--blend", "s.blend", "--deficiencies", "DEUTAN,GREEN"], "'DEUTAN,GREEN': expected distinct names"),
    (["--blend", "s.blend", "--deficiencies", "DEUTAN,DEUTAN"], "'DEUTAN,DEUTAN': expected distinct names"),
    (["--blend", "s.blend", "--by", "LIGHT"], "invalid choice: 'LIGHT'"),
    (["--blend", "s.blend", "--frames", "5-1"], "a range must go up"),
])
def test_bad_arguments_exit_2_naming_the_value(capsys, argv, message):
    with pytest.raises(SystemExit) as exit_:
        parse(*argv)
    assert exit_.value.code == 2
    assert message in capsys.readouterr().err
