"""Which light each slot of a scene's lights group holds, and moving lights in and out of
slots without touching the node graph (see node_groups.blinn_phong.LIGHT_SLOT_BLOCK).

A light that stays keeps its slot; a light added takes the first free slot; a deleted light,
or one that left the scene, frees its slot. Only when the lights do not fit (no free slot
left) or leave more than a block free is the group rebuilt.
"""

from ...node_groups import blinn_phong as bp_spec
from ...node_groups import builder

BLOCK = bp_spec.LIGHT_SLOT_BLOCK


def slot_count(lights: int) -> int:
    """The slots a group for this many lights is built with: whole blocks, one slot free at least."""
    return BLOCK * (lights // BLOCK + 1)


def initial_slots(wanted: list) -> list:
    """The light objects (None: free) a new group for the signatures wanted holds, in order."""
    return [entry[0] for entry in wanted] + [None] * (slot_count(len(wanted)) - len(wanted))


def slot_nodes(tree) -> list:
    """The light nodes of a lights group, in slot order."""
    return sorted((node for node in tree.nodes if bp_spec.SLOT_KEY in node), key=lambda node: node[bp_spec.SLOT_KEY])


def refill(tree, wanted: list) -> bool:
    """Put the lights with the signatures wanted into tree's slots by retargeting drivers;
    False (tree unchanged) when they need another number of slots."""
    nodes = slot_nodes(tree)
    if not len(wanted) < len(nodes) <= slot_count(len(wanted)) + BLOCK:
        return False
    held = [_held(node) for node in nodes]
    keys = {_key(entry) for entry in wanted}
    filled = [entry if _key(entry) in keys else None for entry in held]
    placed = {_key(entry) for entry in filled}
    free = (index for index, entry in enumerate(filled) if entry is None)
    for entry in wanted:
        if _key(entry) not in placed:
            filled[next(free)] = entry
    for node, before, after in zip(nodes, held, filled):
        if before != after:
            _retarget(tree, node, None if after is None else after[0])
    return True


def _held(node):
    """The signature a slot's drivers were made for (its parts None where that light or its
    datablock was deleted from the file), or None for a free slot."""
    if bp_spec.LIGHT_NODE_KEYS[0] not in node:
        return None
    return tuple(node.get(key) for key in bp_spec.LIGHT_NODE_KEYS)


def _key(entry):
    """Comparable form of a signature; None for a free slot or one whose light was deleted."""
    if entry is None or entry[0] is None or entry[1] is None:
        return None
    light_object, data, light_type = entry
    return light_object.as_pointer(), data.as_pointer(), light_type


def _retarget(tree, node, light_object):
    """Make one slot follow light_object (None: free it)."""
    builder.redrive(tree, node, bp_spec.light_drivers(light_object), bp_spec.slot_values(light_object))
    node.label = bp_spec.slot_label(light_object)
    if light_object is None:
        for key in bp_spec.LIGHT_NODE_KEYS:
            node.pop(key, None)
    else:
        for key, value in zip(bp_spec.LIGHT_NODE_KEYS, bp_spec.light_signature(light_object)):
            node[key] = value
