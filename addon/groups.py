"""Finding the add-on's node groups that belong to one scene (its lights, its Blinn-Phong
group, its colour pass): tagged with the spec's id and pointing at the scene."""

import bpy

from ..node_groups import builder

SCENE_KEY = "shading_lab_scene"


def scene_tree(spec, scene):
    """The scene's group built from spec, or None."""
    return builder.find(spec.id, spec.tree_type, lambda tree: tree.get(SCENE_KEY) == scene)


def build_for_scene(spec, scene, **params):
    """Build (or update in place) the scene's group from spec. The first scene gets the spec's
    own name, others '<name> (<scene>)'."""
    tree = scene_tree(spec, scene)
    if tree is None:
        taken = bpy.data.node_groups.get(spec.name)
        name = spec.name if taken is None else f"{spec.name} ({scene.name})"
    else:
        name = tree.name
    tree = builder.build(spec, tree, name=name, new=tree is None, **params)
    tree[SCENE_KEY] = scene
    return tree


def is_current(tree, spec) -> bool:
    return tree is not None and tree.get(builder.VERSION_KEY) == spec.version
