"""The colour pass in a scene's compositor: adding, updating and removing it exactly.

The pass sits between whatever fed the compositor's output and the output: a view-transform
node (the user's view, look, exposure and gamma, so the pass sees what the user sees), then
the scene's "Shading Lab Color Pass" group. While it is active the scene's own view is
'Standard' (so nothing is applied twice) and a stamp note names the pass in every written
file's metadata. What was there before is recorded on the scene (a JSON string property, so
it survives saving) and :func:`remove` puts it back. A split with labels adds one image, the
labels' (packed in the file), which goes with the labels.
"""

import json

import bpy
import numpy as np

from .. import compat
from .groups import build_for_scene, forget, is_current, scene_tree
from ..maths import checks, cvd, daltonize, split_labels
from ..params import color_pass as pass_params
from ...node_groups import color_pass as pass_spec

STATE_KEY = "shading_lab_color_pass"
"""On the scene: JSON of the pass's settings and of what it changed."""
NODE_KEY = "shading_lab_color_pass"
"""On the nodes the pass added to the compositor: their role."""
LABELS_KEY = "shading_lab_split_labels"
"""On the scene: its split labels' image (packed, so the file renders them without the add-on)."""

DEFAULTS = pass_params.DEFAULTS
VIEW_KEYS = ("view_transform", "look", "exposure", "gamma", "use_curve_mapping")
STAMP_KEYS = ("use_stamp_note", "stamp_note_text")


def check_settings(settings: dict) -> dict:
    """Validate the pass's keywords; return them normalised (ValueError names the bad one). A
    keyword missing (the record of a file saved by an older release) takes its default."""
    checked = {key: pass_params.BY_KEYWORD[key].check(value) if key in pass_params.BY_KEYWORD else value
               for key, value in dict(DEFAULTS, **settings).items()}
    pass_params.check_daltonize(checked)
    if checked["deficiency"] is not None:
        cvd.resolve_method(checked["deficiency"], checked["severity"], checked["method"])
    return checked


def note(settings: dict) -> str:
    """The stamp note: what the pass does to every file written under it."""
    parts = [f"encoding {settings['encoding']}"]
    if settings["encoding"] in ("GAMMA", "DIFFERENCE"):
        parts.append(f"gamma {settings['gamma']:g}")
    if settings["encoding"] == "DIFFERENCE":
        parts.append(f"gain {settings['difference_gain']:g}")
    if settings["storage_bits"]:
        parts.append(f"storage {settings['storage_bits']}-bit {settings['storage_encoding']}")
    if settings["deficiency"] is not None:
        method = cvd.resolve_method(settings["deficiency"], settings["severity"], settings["method"])
        parts.append(("daltonized for " if settings["daltonize"] else "")
                     + f"{settings['deficiency']} severity {settings['severity']:g} ({method})")
    if settings["compare"] is not None:
        parts.append(f"split at {settings['compare']:g}" + (" with labels" if settings["split_labels"] else ""))
    return "Shading Lab colour pass: " + ", ".join(parts)


def _is_plain_standard(view: dict) -> bool:
    """The user's view is Standard with nothing on top: the pass needs no view-transform node."""
    return (view["view_transform"] == "Standard" and view["look"] == "None" and view["exposure"] == 0.0
            and view["gamma"] == 1.0)


def _labels_atlas(scene, settings: dict):
    """The split's labels for the graph (see node_groups/color_pass._labels), their image made
    or updated; None (and the image removed) when the pass shows no labels."""
    image = scene.get(LABELS_KEY)
    if settings["compare"] is None or not settings["split_labels"]:
        if image is not None:
            del scene[LABELS_KEY]
            bpy.data.images.remove(image)
        return None
    pixels, boxes = split_labels.atlas(pass_params.split_label_texts(settings))
    height, width = pixels.shape[:2]
    if image is not None and tuple(image.size) != (width, height):
        image.scale(width, height)
    if image is None:
        image = bpy.data.images.new("Shading Lab Split Labels", width, height, alpha=True)
        scene[LABELS_KEY] = image
    image.pixels.foreach_set(pixels[::-1].astype(np.float32).ravel())
    image.pack()
    return image, (width, height), boxes


def _graph_parameters(settings: dict, view: dict, labels=None) -> dict:
    vision = label = None
    if settings["deficiency"] is not None:
        maps = daltonize.daltonize_parameters if settings["daltonize"] else cvd.simulation_parameters
        matrix_1, matrix_2, normal = maps(settings["deficiency"], settings["severity"], settings["method"])
        vision = (_rows(matrix_1), _rows(matrix_2) if matrix_2 is not None else None,
                  tuple(map(float, normal)) if normal is not None else None)
        method = cvd.resolve_method(settings["deficiency"], settings["severity"], settings["method"])
        label = ("daltonized for " if settings["daltonize"] else "") + \
            f"{settings['deficiency']} {settings['severity']:g} ({method})"
    return dict(encoded_input=not _is_plain_standard(view), encoding=settings["encoding"], gamma=settings["gamma"],
                difference_gain=settings["difference_gain"], storage_bits=settings["storage_bits"],
                storage_encoding=settings["storage_encoding"], cvd=vision, cvd_label=label,
                compare=settings["compare"], labels=labels)


def _rows(matrix):
    return tuple(tuple(float(value) for value in row) for row in matrix)


def pass_group(scene):
    """The scene's colour pass group, built for the active pass's settings (or the defaults)."""
    record = state(scene)
    settings = dict(DEFAULTS, **record["settings"]) if record else check_settings(dict(DEFAULTS))
    view = record["view"] if record else _user_view(scene)
    return scene_tree(pass_spec.COLOR_PASS, scene) or build_for_scene(
        pass_spec.COLOR_PASS, scene, **_graph_parameters(settings, view, _labels_atlas(scene, settings)))


def upgrade_all():
    """After a file loads: rebuild each scene's pass group that an older release made, from its
    record (the same settings and view; the group's graph as this release makes it)."""
    for scene in bpy.data.scenes:
        record = state(scene) if scene.library is None else None
        tree = scene_tree(pass_spec.COLOR_PASS, scene)
        if record is None or tree is None or is_current(tree, pass_spec.COLOR_PASS):
            continue
        settings = check_settings(record["settings"])
        build_for_scene(pass_spec.COLOR_PASS, scene,
                        **_graph_parameters(settings, record["view"], _labels_atlas(scene, settings)))


def state(scene):
    """The active pass's record (settings and what it changed), or None."""
    text = scene.get(STATE_KEY)
    return json.loads(text) if text else None


def apply(scene, settings: dict):
    """Add the pass with these settings, or update the active one in place."""
    checks.editable(scene, "scene")
    settings = check_settings(settings)
    record = state(scene)
    if record is None:
        _check_can_add(scene)
    view = record["view"] if record else _user_view(scene)
    parameters = _graph_parameters(settings, view)  # may import colour-science: before any change
    build_for_scene(pass_spec.COLOR_PASS, scene, **dict(parameters, labels=_labels_atlas(scene, settings)))
    if record is None:
        record = _insert(scene)
    record["settings"] = settings
    scene.render.stamp_note_text = note(settings)
    scene[STATE_KEY] = json.dumps(record)


def _user_view(scene) -> dict:
    view = scene.view_settings
    return {key: getattr(view, key) for key in VIEW_KEYS}


def _view_unsupported_reason(view_settings, display_device):
    """Why the pass cannot apply the scene's view in the compositor, or None."""
    if display_device != "sRGB":
        return f"display device {display_device!r}: the colour pass models an sRGB display"
    if view_settings["use_curve_mapping"]:
        return "view curves are on: the colour pass cannot apply them; turn them off"
    return compat.view_unsupported_reason(view_settings)


def _check_can_add(scene):
    reason = _view_unsupported_reason(_user_view(scene), scene.display_settings.display_device)
    if reason:
        raise ValueError(f"scene={scene.name!r}: {reason}")
    tree = compat.compositor_tree(scene)
    if tree is not None:
        socket = compat.output_socket(tree)
        if socket is None or not socket.is_linked:
            raise ValueError(f"scene={scene.name!r}: its compositor has no connected output to pass through")


def _insert(scene) -> dict:
    record = {"view": _user_view(scene), "stamp": {key: getattr(scene.render, key) for key in STAMP_KEYS},
              "compositor": None}
    tree = compat.compositor_tree(scene)
    if tree is None:
        tree, record["compositor"] = compat.new_compositor(scene)
    output = compat.output_socket(tree)
    source = output.links[0].from_socket
    record["link"] = {"from_node": source.node.name, "from_socket": source.identifier,
                      "to_node": output.node.name, "to_socket": output.identifier}
    view_nodes = [] if _is_plain_standard(record["view"]) else compat.view_transform_nodes(
        tree, record["view"], scene.display_settings.display_device)
    group = tree.nodes.new("CompositorNodeGroup")
    group.node_tree = scene_tree(pass_spec.COLOR_PASS, scene)
    group.label = group.name = "Shading Lab Color Pass"
    chain = [*view_nodes, group]
    x, y = output.node.location
    for offset, node in enumerate(reversed(chain), start=1):
        node[NODE_KEY] = "pass" if node is group else "view"
        node.location = (x - 260.0 * offset, y - 200.0)
    tree.links.new(source, chain[0].inputs[0])
    for before, after in zip(chain, chain[1:]):
        tree.links.new(before.outputs[0], after.inputs[0])
    tree.links.new(group.outputs["Image"], output)
    view = scene.view_settings
    view.view_transform, view.look, view.exposure, view.gamma = "Standard", "None", 0.0, 1.0
    scene.render.use_stamp_note = True
    return record


def remove(scene):
    """Take the pass out and put back exactly what was there; no pass: nothing happens."""
    checks.editable(scene, "scene")
    record = state(scene)
    if record is None:
        return
    tree = compat.compositor_tree(scene)
    if tree is not None:
        for node in [node for node in tree.nodes if NODE_KEY in node]:
            tree.nodes.remove(node)
        link = record["link"]
        source, target = tree.nodes.get(link["from_node"]), tree.nodes.get(link["to_node"])
        if source is not None and target is not None:
            tree.links.new(_by_identifier(source.outputs, link["from_socket"]),
                           _by_identifier(target.inputs, link["to_socket"]))
    if record["compositor"] is not None:
        compat.remove_compositor(scene, record["compositor"])
    view = scene.view_settings
    for key in VIEW_KEYS:
        setattr(view, key, record["view"][key])
    for key in STAMP_KEYS:
        setattr(scene.render, key, record["stamp"][key])
    forget(pass_spec.COLOR_PASS, scene)
    _labels_atlas(scene, dict(record["settings"], compare=None))
    del scene[STATE_KEY]


def _by_identifier(sockets, identifier):
    return next(socket for socket in sockets if socket.identifier == identifier)

