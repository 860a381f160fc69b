"""What two_sided does, checked by hand-derived values (README, "The shading model"): off is
OpenGL's one-sided lighting, a back face shaded with the front face's normal, so a light on
the far side of the surface lights it; on, the normal facing the viewer."""

import math

import pytest

import helpers

SIZE = 15  # odd: the middle pixel's centre is on the axis through the lights
AMBIENT, DIFFUSE = 0.1, 0.8
TOLERANCE_FLOAT32 = 1e-6  # the suite's float32 pixel tolerance; measured 3.6e-8 (float32(0.9) - 0.9), every case
# Each light on the plane's axis, 2 units from it, shining along the axis toward it: at the middle
# pixel n.l = +-1 and every cone, lobe and attenuation factor is 1 (classic units, k0 = 1).
FLIP = (math.pi, 0.0, 0.0)


def lit_back_face(api, scene, kind, light_side):
    """The back face of a plane facing +Z, seen from -Z, a light on its front (+Z) or the
    viewer's side (-Z); returns the material."""
    helpers.exact_cycles(scene, SIZE, SIZE)
    helpers.add_camera(scene, (0.0, 0.0, -6.0), FLIP, ortho_scale=2.0)
    material = api.blinn_phong_material(scene=scene, ambient=(AMBIENT,) * 3, diffuse=(DIFFUSE,) * 3,
                                        specular=(0.0, 0.0, 0.0))
    helpers.add_plane(scene, material, size=4.0)
    front = light_side == "FRONT"
    helpers.add_light(scene, kind, location=(0.0, 0.0, 2.0 if front else -2.0),
                      rotation=(0.0, 0.0, 0.0) if front else FLIP, **({"size": 0.1} if kind == "AREA" else {}))
    return material


def middle_pixel(scene, name):
    pixels, _ = helpers.render(scene, name)
    return pixels[SIZE // 2, SIZE // 2, :3]


@pytest.mark.parametrize("light_side", ("FRONT", "VIEWER"))
@pytest.mark.parametrize("kind", helpers.LIGHT_TYPES)
def test_back_faces(api, scene, kind, light_side):
    material = lit_back_face(api, scene, kind, light_side)
    lit, unlit = AMBIENT + DIFFUSE, AMBIENT
    api.update_blinn_phong_material(material, two_sided=False)
    one_sided = middle_pixel(scene, f"one-sided-{kind}-{light_side}")
    assert one_sided == pytest.approx([lit if light_side == "FRONT" else unlit] * 3, abs=TOLERANCE_FLOAT32)
    api.update_blinn_phong_material(material, two_sided=True)
    two_sided = middle_pixel(scene, f"two-sided-{kind}-{light_side}")
    assert two_sided == pytest.approx([lit if light_side == "VIEWER" else unlit] * 3, abs=TOLERANCE_FLOAT32)
