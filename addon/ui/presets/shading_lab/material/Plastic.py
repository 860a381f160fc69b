import bpy
material = getattr(bpy.context, 'material', None) or bpy.context.object.active_material
node = next(n for n in material.node_tree.nodes if n.bl_idname == 'ShaderNodeGroup' and n.node_tree and n.node_tree.get('shading_lab_group') == 'blinn_phong')

node.inputs['Ambient'].default_value = [0.08, 0.01, 0.01, 1.0]
node.inputs['Ambient Light'].default_value = [1.0, 1.0, 1.0, 1.0]
node.inputs['Diffuse'].default_value = [0.8, 0.05, 0.05, 1.0]
node.inputs['Specular'].default_value = [0.6, 0.6, 0.6, 1.0]
node.inputs['Shininess'].default_value = 64.0
node.inputs['Emission'].default_value = [0.0, 0.0, 0.0, 1.0]
node.inputs['Use Ambient'].default_value = True
node.inputs['Use Diffuse'].default_value = True
node.inputs['Use Specular'].default_value = True
node.inputs['Phong'].default_value = False
node.inputs['Gate Specular'].default_value = False
node.inputs['Normalize'].default_value = False
node.inputs['Gamma Space'].default_value = False
