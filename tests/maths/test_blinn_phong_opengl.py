"""tests/blinn_phong_reference.py against a published implementation of the same model: OpenGL's
fixed-function lighting (glLight, glMaterial, glLightModel; The OpenGL Graphics System 2.1,
section 2.14.1) as Mesa's llvmpipe computes it.

Mesa runs headless through EGL (its surfaceless platform) in a compatibility-profile context; the lit
vertex colours are read back as floats with glRenderMode(GL_FEEDBACK) and GL_3D_COLOR, so there is
no 8-bit quantisation. GL clamps colours to [0, 1], so every scene keeps the reference below 1.

The mapping (eye space = world space: the modelview is the identity, the eye at the origin):
  material ambient ka, light-model ambient Ia, material diffuse kd, specular ks, shininess p,
  emission; light i's diffuse = colour I_i diffuse_factor, specular = colour I_i specular_factor,
  ambient 0; attenuation k0, k1, k2; a sun is a directional light (w = 0) toward light.axis.
OpenGL gates the highlight by n.l > 0 (the reference's gate_specular=True); its local viewer is
the eye at the origin, its infinite viewer v = (0, 0, 1).
"""

import ctypes
import os

import numpy as np
import pytest

# PyOpenGL picks its platform when it is imported: EGL (there is no X display). The variable is
# put back at once so that the Blender processes other tests start do not inherit it.
_platform = os.environ.get("PYOPENGL_PLATFORM")
os.environ["PYOPENGL_PLATFORM"] = "egl"
try:
    from OpenGL import EGL, GL  # noqa: E402
finally:
    if _platform is None:
        del os.environ["PYOPENGL_PLATFORM"]
    else:
        os.environ["PYOPENGL_PLATFORM"] = _platform

import blinn_phong_reference as bp  # noqa: E402

# Mesa lights in float32: n.h carries a relative error of about 2^-24, which (n.h)^p multiplies
# by p, i.e. up to 7.6e-6 of the highlight at p = 128. Measured largest difference: 2.2e-6
# (two_coloured_suns_p128, infinite viewer); 7.4e-7 or less at p <= 64.
TOLERANCE_MESA_FLOAT32 = 5e-6
EGL_PLATFORM_SURFACELESS_MESA = 0x31DD  # EGL_MESA_platform_surfaceless: no window system
# Feedback returns window coordinates; the viewport maps eye x, y in [-10, 10] to [0, 200] px.
VIEW_HALF_SIZE = 10.0
VIEWPORT = 200
TOLERANCE_WINDOW_POSITION = 1e-3
POINT_COUNT = 400
TRIANGLE_COUNT = 150
TRIANGLE_EDGE = 0.05

MATERIAL = bp.Material(ambient=(0.10, 0.05, 0.08), ambient_light=(0.3, 0.25, 0.35), diffuse=(0.35, 0.3, 0.2),
                       specular=(0.3, 0.35, 0.25), shininess=32.0, emission=(0.02, 0.01, 0.0))

SCENES = {
    "point_light_attenuated": dict(shininess=32.0, lights=[
        bp.Light("POINT", location=(1.0, 2.0, 3.0), color=(1.0, 0.95, 0.9), intensity=1.6,
                 attenuation=(0.8, 0.15, 0.05))]),
    "two_coloured_suns_p128": dict(shininess=128.0, lights=[
        bp.Light("SUN", axis=(0.3, 0.8, 0.6), color=(1.0, 0.6, 0.3), intensity=0.9),
        bp.Light("SUN", axis=(-0.7, -0.2, 0.4), color=(0.3, 0.5, 1.0), intensity=0.8)]),
    "three_coloured_points_factors": dict(shininess=8.0, lights=[
        bp.Light("POINT", location=(-3.0, 1.0, 2.0), color=(1.0, 0.2, 0.2), intensity=1.2,
                 attenuation=(1.0, 0.2, 0.0), diffuse_factor=0.7, specular_factor=0.4),
        bp.Light("POINT", location=(2.0, -2.0, 0.0), color=(0.2, 1.0, 0.3), intensity=0.9,
                 attenuation=(0.5, 0.0, 0.1), diffuse_factor=1.0, specular_factor=1.5),
        bp.Light("POINT", location=(0.0, 3.0, -3.0), color=(0.3, 0.3, 1.0), intensity=1.0,
                 attenuation=(1.0, 0.1, 0.02), diffuse_factor=0.5, specular_factor=0.8)]),
    "sun_and_point_p64": dict(shininess=64.0, lights=[
        bp.Light("SUN", axis=(0.0, 0.0, 1.0), color=(0.8, 0.8, 0.7), intensity=0.7),
        bp.Light("POINT", location=(0.0, 0.0, -1.0), color=(0.9, 0.7, 1.0), intensity=0.8,
                 attenuation=(1.0, 0.3, 0.1))]),
}


@pytest.fixture(scope="module")
def gl_context():
    """A headless compatibility-profile context drawing into a renderbuffer (feedback needs a
    complete framebuffer)."""
    display = EGL.eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL.EGL_DEFAULT_DISPLAY, None)
    assert EGL.eglInitialize(display, None, None), "EGL (Mesa) could not be initialised"
    attributes = (EGL.EGLint * 5)(EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
                                  EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_NONE)
    config, found = EGL.EGLConfig(), EGL.EGLint()
    assert EGL.eglChooseConfig(display, attributes, ctypes.pointer(config), 1, ctypes.pointer(found))
    assert found.value == 1
    assert EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    context = EGL.eglCreateContext(display, config, EGL.EGL_NO_CONTEXT, None)
    assert EGL.eglMakeCurrent(display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, context)
    assert b"Compatibility" in GL.glGetString(GL.GL_VERSION), GL.glGetString(GL.GL_VERSION)
    framebuffer = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, framebuffer)
    renderbuffer = GL.glGenRenderbuffers(1)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, renderbuffer)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA8, VIEWPORT, VIEWPORT)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, renderbuffer)
    assert GL.glCheckFramebufferStatus(GL.GL_FRAMEBUFFER) == GL.GL_FRAMEBUFFER_COMPLETE
    GL.glViewport(0, 0, VIEWPORT, VIEWPORT)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-VIEW_HALF_SIZE, VIEW_HALF_SIZE, -VIEW_HALF_SIZE, VIEW_HALF_SIZE, -VIEW_HALF_SIZE, VIEW_HALF_SIZE)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    yield GL.glGetString(GL.GL_RENDERER).decode()
    GL.glDeleteFramebuffers(1, [framebuffer])
    GL.glDeleteRenderbuffers(1, [renderbuffer])
    EGL.eglMakeCurrent(display, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, EGL.EGL_NO_CONTEXT)
    EGL.eglDestroyContext(display, context)
    EGL.eglTerminate(display)


def set_gl_lighting(lights, material, *, local_viewer, two_sided):
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_NORMALIZE)
    GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (*material.ambient_light, 1.0))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_LOCAL_VIEWER, int(local_viewer))
    GL.glLightModeli(GL.GL_LIGHT_MODEL_TWO_SIDE, int(two_sided))
    for name, value in ((GL.GL_AMBIENT, material.ambient), (GL.GL_DIFFUSE, material.diffuse),
                        (GL.GL_SPECULAR, material.specular), (GL.GL_EMISSION, material.emission)):
        GL.glMaterialfv(GL.GL_FRONT_AND_BACK, name, (*value, 1.0))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, material.shininess)
    for index in range(GL.glGetIntegerv(GL.GL_MAX_LIGHTS)):
        GL.glDisable(GL.GL_LIGHT0 + index)
    for index, light in enumerate(lights):
        gl_light = GL.GL_LIGHT0 + index
        GL.glEnable(gl_light)
        colour = np.asarray(light.color) * light.intensity
        GL.glLightfv(gl_light, GL.GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
        GL.glLightfv(gl_light, GL.GL_DIFFUSE, (*(colour * light.diffuse_factor), 1.0))
        GL.glLightfv(gl_light, GL.GL_SPECULAR, (*(colour * light.specular_factor), 1.0))
        position = (*light.axis, 0.0) if light.kind == "SUN" else (*light.location, 1.0)
        GL.glLightfv(gl_light, GL.GL_POSITION, position)  # through the identity modelview
        for name, k in zip((GL.GL_CONSTANT_ATTENUATION, GL.GL_LINEAR_ATTENUATION, GL.GL_QUADRATIC_ATTENUATION),
                           light.attenuation):
            GL.glLightf(gl_light, name, k)


def window_xy(positions):
    return (np.asarray(positions)[..., :2] + VIEW_HALF_SIZE) * (VIEWPORT / (2 * VIEW_HALF_SIZE))


def gl_feedback(draw):
    """The vertices GL emits while draw() runs: (window xyz, rgba) float arrays."""
    GL.glFeedbackBuffer(1 << 20, GL.GL_3D_COLOR)
    GL.glRenderMode(GL.GL_FEEDBACK)
    draw()
    records = GL.glRenderMode(GL.GL_RENDER)
    assert GL.glGetError() == GL.GL_NO_ERROR
    vertices = [vertex for record in records for vertex in record[1:]]
    return (np.array([v.vertex for v in vertices], dtype=np.float64),
            np.array([v.color for v in vertices], dtype=np.float64))


def gl_lit_points(positions, normals):
    def draw():
        GL.glBegin(GL.GL_POINTS)
        for position, normal in zip(positions, normals):
            GL.glNormal3dv(normal)
            GL.glVertex3dv(position)
        GL.glEnd()

    window, rgba = gl_feedback(draw)
    assert len(window) == len(positions), "a point was clipped"
    np.testing.assert_allclose(window[:, :2], window_xy(positions), atol=TOLERANCE_WINDOW_POSITION)
    return rgba[:, :3]


def gl_lit_triangles(positions, normals):
    """positions, normals (T, 3, 3): the colour GL gives each vertex, in the input's order
    (feedback may start a polygon at another vertex, so vertices are matched by position)."""
    def draw():
        GL.glBegin(GL.GL_TRIANGLES)
        for position, normal in zip(positions.reshape(-1, 3), normals.reshape(-1, 3)):
            GL.glNormal3dv(normal)
            GL.glVertex3dv(position)
        GL.glEnd()

    window, rgba = gl_feedback(draw)
    expected_xy = window_xy(positions.reshape(-1, 3))
    assert len(window) == len(expected_xy), "a triangle was clipped or culled"
    distance = np.linalg.norm(window[:, None, :2] - expected_xy[None, :, :2], axis=-1)
    order = np.argmin(distance, axis=0)
    assert np.max(distance[order, np.arange(len(expected_xy))]) < TOLERANCE_WINDOW_POSITION
    return rgba[order, :3]


def sample_points(seed, count):
    rng = np.random.default_rng(seed)
    positions = rng.uniform((-3.0, -3.0, -6.0), (3.0, 3.0, -1.0), size=(count, 3))
    normals = rng.normal(size=(count, 3))
    return positions, normals / np.linalg.norm(normals, axis=-1, keepdims=True)


def reference(positions, normals, lights, material, *, viewer, two_sided=True, backfacing=None):
    options = bp.Options(gate_specular=True, viewer=viewer, two_sided=two_sided, camera_axis=(0.0, 0.0, 1.0))
    incoming = -positions  # toward the eye at the origin
    if backfacing is None:
        backfacing = np.zeros(positions.shape[:-1])
    colour = bp.shade(positions, normals, incoming, backfacing, lights, material, options)["color"]
    assert np.max(colour) < 1.0, "keep the scene below 1: GL clamps colours"
    return colour


def gated_points(positions, normals, lights, viewer):
    """Points where some light has n.l <= 0 but n.h > 0: gating changes them."""
    gated = np.zeros(len(positions), dtype=bool)
    for light in lights:
        to_light = (np.broadcast_to(light.axis, positions.shape) if light.kind == "SUN"
                    else np.asarray(light.location) - positions)
        l = to_light / np.linalg.norm(to_light, axis=-1, keepdims=True)
        v = np.broadcast_to((0.0, 0.0, 1.0), positions.shape) if viewer == "INFINITE" else -positions
        v = v / np.linalg.norm(v, axis=-1, keepdims=True)
        h = (l + v) / np.linalg.norm(l + v, axis=-1, keepdims=True)
        gated |= (np.sum(normals * l, axis=-1) <= 0) & (np.sum(normals * h, axis=-1) > 0)
    return gated


@pytest.mark.parametrize("viewer", ["LOCAL", "INFINITE"])
@pytest.mark.parametrize("scene_name", list(SCENES))
def test_reference_matches_opengl_fixed_function(gl_context, scene_name, viewer):
    scene = SCENES[scene_name]
    material = bp.Material(**{**vars(MATERIAL), "shininess": scene["shininess"]})
    positions, normals = sample_points(sorted(SCENES).index(scene_name), POINT_COUNT)
    set_gl_lighting(scene["lights"], material, local_viewer=viewer == "LOCAL", two_sided=False)
    expected = reference(positions, normals, scene["lights"], material, viewer=viewer)
    assert np.count_nonzero(gated_points(positions, normals, scene["lights"], viewer)) > 10
    np.testing.assert_allclose(gl_lit_points(positions, normals), expected, rtol=0, atol=TOLERANCE_MESA_FLOAT32)


@pytest.mark.parametrize("two_sided", [True, False])
def test_back_faces_match_opengl_two_sided_and_one_sided(gl_context, two_sided):
    """OpenGL's two-sided model lights a back face with the reversed normal (the normal the
    renderer shows, facing the viewer); one-sided lights it with the front normal."""
    scene = SCENES["three_coloured_points_factors"]
    material = bp.Material(**{**vars(MATERIAL), "shininess": 16.0})
    centres, normals = sample_points(7, TRIANGLE_COUNT * 3)
    corners = np.array([(0.0, 0.0, 0.0), (TRIANGLE_EDGE, 0.0, 0.0), (0.0, TRIANGLE_EDGE, 0.0)])
    back = np.arange(TRIANGLE_COUNT) % 2 == 1
    corners = np.where(back[:, None, None], corners[[0, 2, 1]], corners)  # clockwise on screen: back-facing
    positions = centres[:TRIANGLE_COUNT, None, :] + corners
    normals = normals.reshape(TRIANGLE_COUNT, 3, 3)
    backfacing = np.broadcast_to(back[:, None], (TRIANGLE_COUNT, 3)).astype(float)
    shading_normals = np.where(backfacing[..., None] > 0.5, -normals, normals)  # as a renderer shows them
    set_gl_lighting(scene["lights"], material, local_viewer=True, two_sided=two_sided)
    expected = reference(positions, shading_normals, scene["lights"], material, viewer="LOCAL",
                         two_sided=two_sided, backfacing=backfacing)
    got = gl_lit_triangles(positions, normals).reshape(TRIANGLE_COUNT, 3, 3)
    np.testing.assert_allclose(got, expected, rtol=0, atol=TOLERANCE_MESA_FLOAT32)
