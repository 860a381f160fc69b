"""Install a built Shading Lab zip into the user repository of this Blender's profile
(BLENDER_USER_RESOURCES), enable it and save the preferences, so that a later Blender started
with the same BLENDER_USER_RESOURCES has the extension as an installed user would:

    install_zip.py -- ZIP
"""

import sys

import bpy

zip_path = sys.argv[sys.argv.index("--") + 1]
result = bpy.ops.extensions.package_install_files(filepath=zip_path, repo="user_default", enable_on_install=True)
assert result == {"FINISHED"}, result
assert "bl_ext.user_default.shading_lab" in bpy.context.preferences.addons, "the extension should be enabled"
bpy.ops.wm.save_userpref()
print("INSTALLED", bpy.utils.user_resource("CONFIG"))
