"""A small declarative builder for node groups.

A group is described once as a :class:`GroupSpec`: its interface (sockets in panels) and a
function that records its nodes on a :class:`Graph`. :func:`build` realises the spec in a
``bpy`` node tree, idempotently: the tree is found by its tag (never ``Name.001``), its
interface is updated in place (sockets keep their identifiers, so group nodes keep their
values and links) and its nodes are rebuilt. The spec's version is stored on the tree so
that files made by older releases can be recognised and upgraded.
"""

from __future__ import annotations

import dataclasses
from typing import Any, Callable

import bpy

TAG = "shading_lab_group"
VERSION_KEY = "shading_lab_version"

SOCKET_TYPES = {
    "FLOAT": "NodeSocketFloat",
    "INT": "NodeSocketInt",
    "BOOL": "NodeSocketBool",
    "VECTOR": "NodeSocketVector",
    "COLOR": "NodeSocketColor",
    "SHADER": "NodeSocketShader",
}


@dataclasses.dataclass(frozen=True)
class Socket:
    """One interface socket. ``kind`` is a key of :data:`SOCKET_TYPES`."""

    name: str
    kind: str
    default: Any = None
    min: float | None = None
    max: float | None = None
    description: str = ""
    subtype: str | None = None
    hide_value: bool = False
    panel: str | None = None


@dataclasses.dataclass(frozen=True)
class GroupSpec:
    """A node group defined once: id (the tag), display name, version, interface, graph."""

    id: str
    name: str
    version: int
    tree_type: str
    inputs: tuple[Socket, ...]
    outputs: tuple[Socket, ...]
    graph: Callable[..., None]
    description: str = ""


@dataclasses.dataclass(frozen=True)
class Var:
    """A driver variable reading ``path`` from ``id`` (id_type 'OBJECT', 'LIGHT', ...), or from
    the active scene when id_type is 'SCENE_CONTEXT' (follows the scene being rendered)."""

    name: str
    id_type: str
    id: Any
    path: str


@dataclasses.dataclass(frozen=True)
class Driver:
    """A driver with a simple expression: Blender evaluates it without Python, so files keep
    following it with auto-run disabled and without the add-on."""

    expression: str
    variables: tuple[Var, ...]


class Out:
    """A reference to one output socket of a recorded node."""

    __slots__ = ("node", "socket")

    def __init__(self, node: "Node", socket: str | int):
        self.node = node
        self.socket = socket


class Node:
    """A recorded node: type, properties, input values or links, frame label."""

    def __init__(self, bl_idname: str, props: dict, inputs: dict, label: str | None, frame: str | None):
        self.custom: dict[str, Any] = {}
        self.bl_idname = bl_idname
        self.props = props
        self.inputs = inputs
        self.label = label
        self.frame = frame
        self.drivers: list[tuple[str | int, int, Driver]] = []

    def __getitem__(self, socket: str | int) -> Out:
        return Out(self, socket)

    @property
    def out(self) -> Out:
        return Out(self, 0)

    def drive(self, socket: str | int, driver: Driver, index: int = -1) -> "Node":
        """Drive an input's value (index: the component of a vector or colour, -1 for a scalar)."""
        self.drivers.append((socket, index, driver))
        return self


class Graph:
    """Records nodes. Helpers return :class:`Out` references that later nodes take as inputs."""

    def __init__(self):
        self.nodes: list[Node] = []
        self.current_frame: str | None = None
        self.group_input = self.add("NodeGroupInput")
        self.group_output_links: dict[str, Any] = {}

    # -- recording -------------------------------------------------------------------
    def add(self, bl_idname: str, inputs: dict | None = None, label: str | None = None, **props) -> Node:
        node = Node(bl_idname, props, dict(inputs or {}), label, self.current_frame)
        self.nodes.append(node)
        return node

    def frame(self, label: str | None):
        """Nodes recorded after this call go into a frame with this label (None: no frame)."""
        self.current_frame = label

    def input(self, name: str) -> Out:
        return self.group_input[name]

    def output(self, **links):
        self.group_output_links.update(links)

    # -- shorthands for the nodes used everywhere ------------------------------------
    def math(self, operation: str, a, b=None, c=None, *, clamp: bool = False, label=None) -> Out:
        node = self.add("ShaderNodeMath", _indexed(a, b, c), label, operation=operation, use_clamp=clamp)
        return node.out

    def vmath(self, operation: str, a, b=None, c=None, *, scale=None, label=None) -> Out:
        inputs = _indexed(a, b, c)
        if scale is not None:
            inputs["Scale"] = scale
        node = self.add("ShaderNodeVectorMath", inputs, label, operation=operation)
        return node["Value"] if operation in ("DOT_PRODUCT", "LENGTH", "DISTANCE") else node["Vector"]

    def mix(self, data_type: str, factor, a, b, *, per_component: bool = False, label=None) -> Out:
        """Linear mix a -> b; data_type FLOAT, VECTOR or RGBA (factor is never clamped).

        per_component: a vector factor, one per component (VECTOR only).
        """
        suffix = {"FLOAT": "Float", "VECTOR": "Vector", "RGBA": "Color"}[data_type]
        props = {"data_type": data_type, "clamp_factor": False}
        if per_component:
            props["factor_mode"] = "NON_UNIFORM"
        factor_socket = "Factor_Vector" if per_component else "Factor_Float"
        node = self.add(
            "ShaderNodeMix", {factor_socket: factor, f"A_{suffix}": a, f"B_{suffix}": b}, label, **props
        )
        return node[f"Result_{suffix}"]

    def combine_xyz(self, x=0.0, y=0.0, z=0.0, *, label=None) -> Node:
        return self.add("ShaderNodeCombineXYZ", {"X": x, "Y": y, "Z": z}, label)

    def group(self, tree_name: str, inputs: dict, *, label=None) -> Node:
        return self.add("ShaderNodeGroup", inputs, label, node_tree=tree_name)


def _indexed(*values) -> dict:
    return {i: v for i, v in enumerate(values) if v is not None}


# -- realising a spec in bpy ------------------------------------------------------------
def find(spec_id: str, tree_type: str | None = None):
    """The node tree tagged with spec_id (of tree_type, if given), or None."""
    for tree in bpy.data.node_groups:
        if tree.get(TAG) == spec_id and (tree_type is None or tree.bl_idname == tree_type):
            return tree
    return None


def build(spec: GroupSpec, tree=None, *, name: str | None = None, new: bool = False, **params):
    """Create or update the group for spec in place and return it.

    tree: an existing tree to update (default: the one tagged spec.id, else a new one; with
    new=True always a new one, for groups made once per scene).
    params: passed to spec.graph (for groups generated from the scene, such as its lights).
    """
    if tree is None and not new:
        tree = find(spec.id, spec.tree_type)
    if tree is None:
        tree = bpy.data.node_groups.new(name or spec.name, spec.tree_type)
    elif name is not None and tree.name != name:
        tree.name = name
    tree.description = spec.description
    _sync_interface(tree, spec)
    graph = Graph()
    spec.graph(graph, **params)
    realise(tree, graph)
    tree[TAG] = spec.id
    tree[VERSION_KEY] = spec.version
    return tree


def _sync_interface(tree, spec: GroupSpec):
    """Make tree.interface equal spec's, keeping matching sockets (and their identifiers)."""
    interface = tree.interface
    wanted = [(s, "INPUT") for s in spec.inputs] + [(s, "OUTPUT") for s in spec.outputs]
    existing = {
        (item.name, item.in_out, item.socket_type): item
        for item in interface.items_tree
        if item.item_type == "SOCKET"
    }
    keep = set()
    for socket, in_out in wanted:
        key = (socket.name, in_out, SOCKET_TYPES[socket.kind])
        if key in existing:
            keep.add(existing[key].identifier)
    for item in list(interface.items_tree):
        if item.item_type == "SOCKET" and item.identifier not in keep:
            interface.remove(item)
    for item in list(interface.items_tree):
        if item.item_type == "PANEL":
            interface.remove(item, move_content_to_parent=True)
    current = {
        (item.name, item.in_out, item.socket_type): item
        for item in interface.items_tree
        if item.item_type == "SOCKET"
    }
    panels = {}
    position = 0
    for socket, in_out in wanted:
        key = (socket.name, in_out, SOCKET_TYPES[socket.kind])
        item = current.get(key) or interface.new_socket(
            socket.name, in_out=in_out, socket_type=SOCKET_TYPES[socket.kind]
        )
        _configure(item, socket)
        if socket.panel is None:
            interface.move(item, position)
            position += 1
    for socket, in_out in wanted:
        if socket.panel is None:
            continue
        if socket.panel not in panels:
            panels[socket.panel] = interface.new_panel(socket.panel)
        key = (socket.name, in_out, SOCKET_TYPES[socket.kind])
        item = next(i for i in interface.items_tree if i.item_type == "SOCKET"
                    and (i.name, i.in_out, i.socket_type) == key)
        interface.move_to_parent(item, panels[socket.panel], len(panels[socket.panel].interface_items))


def _configure(item, socket: Socket):
    item.description = socket.description
    item.hide_value = socket.hide_value
    if socket.subtype is not None and hasattr(item, "subtype"):
        item.subtype = socket.subtype
    if socket.default is not None:
        item.default_value = socket.default
    if socket.min is not None:
        item.min_value = socket.min
    if socket.max is not None:
        item.max_value = socket.max


def realise(tree, graph: Graph):
    """Replace tree's nodes with graph's nodes and links; lay them out by depth."""
    tree.nodes.clear()
    frames = {}
    made = {}
    for node in graph.nodes:
        bl_node = tree.nodes.new(node.bl_idname)
        for prop, value in node.props.items():
            if prop == "node_tree":
                value = bpy.data.node_groups[value] if isinstance(value, str) else value
            setattr(bl_node, prop, value)
        if node.label:
            bl_node.label = node.label
        for key, value in node.custom.items():
            bl_node[key] = value
        if node.frame:
            if node.frame not in frames:
                frames[node.frame] = tree.nodes.new("NodeFrame")
                frames[node.frame].label = node.frame
            bl_node.parent = frames[node.frame]
        made[id(node)] = bl_node
    output = tree.nodes.new("NodeGroupOutput")
    links = tree.links
    for node in graph.nodes:
        bl_node = made[id(node)]
        for key, value in node.inputs.items():
            socket = _socket(bl_node.inputs, key)
            if isinstance(value, Out):
                links.new(_socket(made[id(value.node)].outputs, value.socket), socket)
            else:
                socket.default_value = value
    for name, value in graph.group_output_links.items():
        links.new(_socket(made[id(value.node)].outputs, value.socket), output.inputs[name])
    _install_drivers(tree, graph, made)
    _layout(graph, made, output)
    return made


def _socket(sockets, key):
    """A socket by index, identifier (Mix: 'A_Color') or name (group nodes: 'Shininess')."""
    if isinstance(key, int):
        return sockets[key]
    for socket in sockets:
        if socket.identifier == key:
            return socket
    return sockets[key]


def _install_drivers(tree, graph: Graph, made: dict):
    if tree.animation_data:
        for fcurve in list(tree.animation_data.drivers):
            tree.animation_data.drivers.remove(fcurve)
    for node in graph.nodes:
        for socket, index, spec in node.drivers:
            _add_driver(_socket(made[id(node)].inputs, socket), index, spec)


def redrive(tree, bl_node, drivers, values: dict):
    """Replace the drivers of one node of tree: its inputs get values (socket name -> value),
    then drivers ((socket, component index, Driver) as :meth:`Node.drive` takes them). The
    node graph itself is left as it is."""
    prefix = f'nodes["{bl_node.name}"].'
    if tree.animation_data:
        for fcurve in [f for f in tree.animation_data.drivers if f.data_path.startswith(prefix)]:
            tree.animation_data.drivers.remove(fcurve)
    for name, value in values.items():
        bl_node.inputs[name].default_value = value
    for socket, index, spec in drivers:
        _add_driver(_socket(bl_node.inputs, socket), index, spec)


def _add_driver(socket, index: int, spec: Driver):
    driver = socket.driver_add("default_value", index).driver
    driver.type = "SCRIPTED"
    for var_spec in spec.variables:
        var = driver.variables.new()
        var.name = var_spec.name
        target = var.targets[0]
        if var_spec.id_type == "SCENE_CONTEXT":
            var.type = "CONTEXT_PROP"
            target.context_property = "ACTIVE_SCENE"
        else:
            var.type = "SINGLE_PROP"
            target.id_type = var_spec.id_type
            target.id = var_spec.id
        target.data_path = var_spec.path
    driver.expression = spec.expression
    if not driver.is_simple_expression:
        raise AssertionError(f"driver expression needs Python: {spec.expression!r}")


def _layout(graph: Graph, made: dict, output):
    depth = {}
    for node in graph.nodes:
        sources = [v.node for v in node.inputs.values() if isinstance(v, Out)]
        depth[id(node)] = 1 + max((depth[id(s)] for s in sources), default=-1)
    rows: dict[int, int] = {}
    for node in graph.nodes:
        column = depth[id(node)]
        row = rows.get(column, 0)
        rows[column] = row + 1
        made[id(node)].location = (column * 220.0, -row * 180.0)
    output.location = ((max(depth.values(), default=0) + 1) * 220.0, 0.0)
