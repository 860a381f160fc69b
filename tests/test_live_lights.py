"""The lights are followed live in batch renders: every render matches the reference for the
lights present, with no call to the add-on between renders."""

import json
import math

import bpy

import helpers
from conftest import extension_module
from helpers import assert_matches_reference, make, stage

bp_spec = extension_module("node_groups.blinn_phong")


def lights_in(scene):
    return [obj for obj in scene.objects if obj.type == "LIGHT"]


def test_move_rename_recolour_add_hide_delete_exclude(api, scene):
    stage(scene)
    make(api, scene)
    key = helpers.add_light(scene, "POINT", name="Key", location=(2.0, 1.0, 2.5))
    assert_matches_reference(scene, {}, "live-first")

    key.location = (-2.0, 0.5, 3.0)
    key.data.color = (1.0, 0.4, 0.2)
    assert_matches_reference(scene, {}, "live-moved-recoloured")

    api.set_classic_light(key, intensity=2.5, linear=0.3)
    assert_matches_reference(scene, {}, "live-classic-changed")

    key.name = "Renamed Key"
    key.data.name = "Renamed Key Data"
    assert_matches_reference(scene, {}, "live-renamed")

    fill = helpers.add_light(scene, "SUN", name="Fill", rotation=(0.6, -0.3, 0.0), color=(0.3, 0.4, 1.0))
    panel = helpers.add_stage_light(scene, "AREA", name="Panel", color=(1.0, 0.8, 0.3))
    assert_matches_reference(scene, {}, "live-added")

    panel.rotation_euler = (0.6, -0.5, 0.0)  # the lobe follows the light's axis
    panel.scale = (2.0, 0.5, 1.0)
    assert_matches_reference(scene, {}, "live-area-turned")

    key.hide_render = True
    assert_matches_reference(scene, {}, "live-hidden", lights=[fill, panel])

    bpy.data.objects.remove(key)
    bpy.data.objects.remove(panel)
    assert_matches_reference(scene, {}, "live-deleted", lights=[fill])

    side = bpy.data.collections.new("Side lights")
    scene.collection.children.link(side)
    # A soft cone: its edge multiplies float32 error in l.axis by 1.5 / ((1 - cos(size / 2)) blend).
    spot = helpers.add_light(scene, "SPOT", name="Spot", location=(0.0, 0.0, 4.0), spot_size=math.radians(40),
                             spot_blend=0.6)
    scene.collection.objects.unlink(spot)
    side.objects.link(spot)
    assert_matches_reference(scene, {}, "live-in-collection", lights=[fill, spot])
    bpy.context.view_layer.layer_collection.children["Side lights"].exclude = True
    assert_matches_reference(scene, {}, "live-excluded", lights=[fill])


def lights_graph(scene):
    """The lights group's nodes and links, by pointer: what EEVEE compiles (its drivers aside)."""
    tree = bpy.data.node_groups[bp_spec.LIGHTS_NAME]
    return ([node.as_pointer() for node in tree.nodes],
            [(link.from_socket.as_pointer(), link.to_socket.as_pointer()) for link in tree.links])


def slots_held(scene):
    tree = bpy.data.node_groups[bp_spec.LIGHTS_NAME]
    slots = sorted((node for node in tree.nodes if bp_spec.SLOT_KEY in node), key=lambda node: node[bp_spec.SLOT_KEY])
    return [node.get(bp_spec.LIGHT_NODE_KEYS[0]) for node in slots]


def test_added_and_deleted_lights_take_and_free_slots_without_changing_the_graph(api, scene):
    """A light added, deleted or retyped while the lights group has a free slot only points a
    slot's drivers at it: the group's nodes and links stay (EEVEE has nothing to recompile;
    bench 9 times it) and every render follows the lights. The light that takes the last
    free slot adds a block of slots."""
    block = bp_spec.LIGHT_SLOT_BLOCK
    stage(scene)
    make(api, scene)
    key = helpers.add_light(scene, "POINT", name="Key", location=(2.0, 1.0, 2.5))
    assert_matches_reference(scene, {}, "slots-one")
    graph = lights_graph(scene)
    assert slots_held(scene) == [key] + [None] * (block - 1)

    spot = helpers.add_light(scene, "SPOT", name="Spot", location=(0.0, 0.0, 4.0), spot_size=math.radians(40),
                             spot_blend=0.6)
    assert_matches_reference(scene, {}, "slots-added")
    assert lights_graph(scene) == graph and slots_held(scene)[:2] == [key, spot]

    bpy.data.objects.remove(key)
    assert_matches_reference(scene, {}, "slots-deleted")
    assert lights_graph(scene) == graph and slots_held(scene)[:2] == [None, spot]

    spot.data.type = "SUN"
    assert_matches_reference(scene, {}, "slots-retyped")
    assert lights_graph(scene) == graph

    added = [helpers.add_light(scene, "POINT", name=f"Fill {index}", location=(-2.0, index - 1.0, 3.0))
             for index in range(block - 1)]
    assert_matches_reference(scene, {}, "slots-grown")
    assert lights_graph(scene) != graph
    assert sorted(light.name for light in slots_held(scene) if light) == sorted(["Spot"] + [o.name for o in added])
    assert len(slots_held(scene)) == 2 * block


TYPE_SEQUENCE = ("POINT", "SPOT", "AREA", "SUN", "POINT", "AREA", "POINT")
"""The light's type, changed between renders: into every type and out of it again (AREA from
and back to POINT, as the add-on's sync before each render must follow)."""
assert set(TYPE_SEQUENCE) == set(helpers.LIGHT_TYPES)


def test_type_change_and_animation(api, scene):
    stage(scene)
    make(api, scene)
    light = helpers.add_light(scene, "POINT", location=(1.0, 1.0, 3.0), rotation=(0.4, 0.3, 0.0))
    for index, kind in enumerate(TYPE_SEQUENCE):
        light.data.type = kind
        if kind == "SPOT":
            light.data.spot_size = math.radians(60)
        assert_matches_reference(scene, {}, f"type-{index}-{kind.lower()}")

    light.location = (1.0, 1.0, 3.0)
    light.keyframe_insert("location", frame=1)
    light.location = (-1.5, 0.0, 2.5)
    light.keyframe_insert("location", frame=10)
    scene.frame_set(10)
    assert_matches_reference(scene, {}, "animated-frame-10")
    scene.frame_set(1)
    assert_matches_reference(scene, {}, "animated-frame-1")


def test_scene_without_lights_renders_ambient_and_emission(api, scene):
    stage(scene)
    keywords = dict(ambient=(0.2, 0.1, 0.05), emission=(0.05, 0.0, 0.1))
    make(api, scene, **keywords)
    _, reference, hit = assert_matches_reference(scene, keywords, "no-lights", lights=[])
    assert abs(reference[hit] - (0.25, 0.1, 0.15)).max() < 1e-12


def test_frame_change_before_the_first_evaluation(api, scene):
    # A light added after the material, its classic properties created by the add-on, and a
    # frame change before anything was evaluated: the drivers must still see the properties.
    stage(scene)
    make(api, scene)
    helpers.add_light(scene, "SUN", rotation=(0.4, 0.3, 0.0))
    scene.frame_set(1)
    assert_matches_reference(scene, {}, "frame-set-first")


def test_each_scene_has_its_own_lights(api, scene):
    stage(scene)
    make(api, scene)
    helpers.add_light(scene, "SUN", name="First Sun", rotation=(0.4, 0.3, 0.0))
    other = bpy.data.scenes.new("Other")
    stage(other)
    make(api, other, diffuse=(0.2, 0.7, 0.3))
    helpers.add_light(other, "POINT", name="Other Point", location=(-1.5, 1.0, 3.0), color=(1.0, 0.3, 0.2))
    assert_matches_reference(other, dict(diffuse=(0.2, 0.7, 0.3)), "other-scene")
    assert_matches_reference(scene, {}, "first-scene")
    groups = sorted(group.name for group in bpy.data.node_groups if "Lights" in group.name)
    assert groups == [".Shading Lab Lights", ".Shading Lab Lights (Other)"]


COMPILES_TIMEOUT = 900


def test_eevee_compiles_nothing_for_a_point_light_added_moved_or_deleted(tmp_path):
    """What the free light slots are for, counted in a fresh EEVEE process
    (tests/scripts/eevee_compiles.py): a point light added, moved, recoloured or deleted makes
    Mesa compile no shader; the light that takes the last free slot grows the group, and that
    compile is counted (the count sees compiles)."""
    dump = tmp_path / "shaders"
    dump.mkdir()
    helpers.run_blender("eevee_compiles.py", tmp_path, timeout=COMPILES_TIMEOUT,
                        env={"MESA_SHADER_DUMP_PATH": str(dump), "MESA_SHADER_CACHE_DISABLE": "true"})
    report = json.loads((tmp_path / "report.json").read_text())
    assert report["first render"] > 0, report
    assert report["steady render"] == 0, report
    assert report["point light added"] == 0, report
    assert report["light moved, power and color changed"] == 0, report
    assert report["point light deleted"] == 0, report
    assert report["last free slot taken"] > 0, report
    assert report["slots"] == 3 * bp_spec.LIGHT_SLOT_BLOCK, report
