"""The chromaticity diagram operator (Image editor, Image menu). Registration and menus are
wired elsewhere: register the classes in CLASSES."""

import bpy

from .. import api
from ..scene import chromaticity as chromaticity_setup
from .words import report_error


class SHADING_LAB_OT_chromaticity_diagram(bpy.types.Operator):
    """Write the CIE 1931 chromaticity diagram of the image's pixels as a PNG (next to the
    image, or to the chosen file path) and open it as a new image"""

    bl_idname = "shading_lab.chromaticity_diagram"
    bl_label = "Chromaticity Diagram"
    bl_options = {"REGISTER", "UNDO"}

    filepath: bpy.props.StringProperty(
        name="File Path", subtype="FILE_PATH",
        description="The PNG to write; empty: next to the image as NAME_chromaticity.png")
    color_space: bpy.props.EnumProperty(
        name="Color Space", items=[("sRGB", "sRGB", "sRGB / Rec.709 primaries, D65 white")], default="sRGB")

    @classmethod
    def poll(cls, context):
        space = getattr(context, "space_data", None)
        if space is None or space.type != "IMAGE_EDITOR" or space.image is None:
            cls.poll_message_set("Needs an Image editor showing an image")
            return False
        return True

    def execute(self, context):
        space = context.space_data
        image = space.image
        path = self.filepath or chromaticity_setup.default_path(image)
        try:
            written = api.chromaticity_diagram(image, path, color_space=self.color_space)
        except ValueError as error:
            return report_error(self, error)
        result = bpy.data.images.load(written, check_existing=True)
        result.reload()
        space.image = result
        self.report({"INFO"}, f"Chromaticity diagram written to {written}")
        return {"FINISHED"}


CLASSES = (SHADING_LAB_OT_chromaticity_diagram,)
