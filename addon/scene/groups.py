"""Finding the add-on's node groups that belong to one scene (its lights, its Blinn-Phong
group, its colour pass): the scene holds a pointer to each, under the spec's id. (The scene
points at its groups, as it points at its compositor; a group pointing back at its scene
upset Blender's user counts on undo.)"""

import bpy

from ...node_groups import builder

SCENE_KEY_PREFIX = "shading_lab_group_"


def _key(spec) -> str:
    return SCENE_KEY_PREFIX + spec.id


def scene_tree(spec, scene):
    """The scene's group built from spec, or None."""
    tree = scene.get(_key(spec))
    if isinstance(tree, bpy.types.NodeTree) and tree.get(builder.TAG) == spec.id:
        return tree
    return None


def build_for_scene(spec, scene, **params):
    """Build (or update in place) the scene's group from spec. The first scene gets the spec's
    own name, others '<name> (<scene>)'."""
    tree = scene_tree(spec, scene)
    if tree is None:
        name = spec.name if spec.name not in bpy.data.node_groups else f"{spec.name} ({scene.name})"
    else:
        name = kept_name(spec, tree)
    tree = builder.build(spec, tree, name=name, new=tree is None, **params)
    scene[_key(spec)] = tree
    return tree


def kept_name(spec, tree) -> str:
    """The name an existing group keeps when it is rebuilt: its own, with the leading dot of
    an internal group added if an older release made it without."""
    if spec.name.startswith(".") and not tree.name.startswith("."):
        return "." + tree.name
    return tree.name


def is_current(tree, spec) -> bool:
    return tree is not None and tree.get(builder.VERSION_KEY) == spec.version


def forget(spec, scene):
    """Drop the scene's pointer to its group from spec; remove the group if nothing else uses it."""
    tree = scene_tree(spec, scene)
    scene.pop(_key(spec), None)
    if tree is not None and tree.users == 0:
        bpy.data.node_groups.remove(tree)
