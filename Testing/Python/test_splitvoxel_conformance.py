"""vtkSplitVoxelVolumeMapper against VTK's own vtkFixedPointVolumeRayCastMapper (issue 28), in
an OpenGL window (run under xvfb-run): the settings VTK's mappers honour change svx's picture as
they change VTK's, and the two pictures agree.

Each setting is drawn by both mappers on the same volume, camera and vtkVolumeProperty. The
checks: the pixels each mapper leaves empty are nearly the same (their intersection over
union), the pictures are close (PSNR, 8-bit RGB), and a setting that changes VTK's picture
changes svx's. Where they draw is compared to a pixel, what they draw away from the edges (each
mapper's sampling of the bounds, its outermost voxels' centres, differs there). Analytic volumes (a graded ball and a graded box, so that no boundary is
sharper than the mappers' sampling) run always; ct_engine too where ../shared/data holds it.
"""

import os
import pathlib

import numpy as np
import pytest
import vtk
from vtkmodules.util import numpy_support

import splitvoxel
from test_splitvoxel_mapper import read_window

DATA = pathlib.Path(os.environ.get("SVX_DATA_DIR", pathlib.Path(__file__).resolve().parents[3] / "shared" / "data"))
SIZE = 200
N = 64


def graded_ball():
    """A ball of radius 26 voxels whose value falls from 250 at its centre to 50 at its edge,
    inside a box of value 0."""
    z, y, x = np.indices((N, N, N)).astype(np.float32)
    r = np.sqrt((x - 31.5) ** 2 + (y - 30.0) ** 2 + (z - 33.0) ** 2)
    return image_of(np.where(r < 26.0, 250.0 - 200.0 * r / 26.0, 0.0))


def graded_box(n=N):
    """Values from 40 in one corner of the box to 250 in the other, smoothly: every cropping
    region holds something to see."""
    z, y, x = np.indices((n, n, n)).astype(np.float32) / (n - 1)
    return image_of(40.0 + 210.0 * (0.5 * x + 0.3 * y + 0.2 * z) + 20.0 * np.sin(6.0 * x) * np.cos(5.0 * y))


def image_of(values):
    values = np.clip(values, 0, 255).astype(np.uint8)
    image = vtk.vtkImageData()
    image.SetDimensions(*values.shape[::-1])
    image.SetSpacing(1.0, 0.8, 1.2)
    image.SetOrigin(-10.0, 5.0, 2.0)
    array = numpy_support.numpy_to_vtk(values.ravel(), deep=True)
    array.SetName("values")
    image.GetPointData().SetScalars(array)
    return image


def ramp_property(image, shade, floor=0.0):
    lo, hi = image.GetScalarRange()
    prop = vtk.vtkVolumeProperty()
    prop.SetShade(shade)
    prop.SetInterpolationTypeToLinear()
    colour = vtk.vtkColorTransferFunction()
    colour.AddRGBPoint(lo, 0.3, 0.2, 0.15)
    colour.AddRGBPoint(lo + 0.5 * (hi - lo), 0.9, 0.5, 0.3)
    colour.AddRGBPoint(hi, 1.0, 1.0, 0.95)
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(lo, floor)
    opacity.AddPoint(lo + 0.15 * (hi - lo), floor)
    opacity.AddPoint(lo + 0.6 * (hi - lo), 0.15)
    opacity.AddPoint(hi, 0.6)
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(min(image.GetSpacing()))
    return prop


_WINDOW = []


def window_for_the_tests():
    """One window for every picture: one X connection, not one per picture."""
    if not _WINDOW:
        window = vtk.vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.SetMultiSamples(0)
        window.SetSize(SIZE, SIZE)
        _WINDOW.append(window)
    return _WINDOW[0]


def render(image, prop, mapper_name, setting, zoom=1.0):
    window = window_for_the_tests()
    window.GetRenderers().RemoveAllItems()
    renderer = vtk.vtkRenderer()
    window.AddRenderer(renderer)
    if mapper_name == "svx":
        mapper = splitvoxel.vtkSplitVoxelVolumeMapper()
        mapper.SetInputKind(mapper.INTENSITY)
    elif mapper_name == "gpu":
        # VTK's GPU mapper (Benchmarks/conformance_benchmark.py: on Mesa, the yardstick).
        mapper = vtk.vtkGPUVolumeRayCastMapper()
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(0.5 * min(image.GetSpacing()))
    else:
        mapper = vtk.vtkFixedPointVolumeRayCastMapper()
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(0.5 * min(image.GetSpacing()))
        mapper.SetImageSampleDistance(1.0)
    mapper.SetInputData(image)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer.AddVolume(volume)
    setting(mapper, volume, image.GetBounds())
    if hasattr(setting, "lights"):
        setting.lights(renderer)
    camera = renderer.GetActiveCamera()
    if hasattr(setting, "camera"):
        setting.camera(camera)
    renderer.ResetCamera(volume.GetBounds())
    camera.Azimuth(30)
    camera.Elevation(20)
    camera.Zoom(zoom)
    if hasattr(setting, "dolly"):
        camera.Dolly(setting.dolly)
    renderer.ResetCameraClippingRange()
    if hasattr(setting, "clipping_range"):
        setting.clipping_range(camera)
    window.Render()
    return read_window(window)


def psnr(a, b):
    mse = np.mean((a - b) ** 2) / 255.0**2
    return float("inf") if mse == 0 else 10.0 * np.log10(1.0 / mse)


def drawn(rgb):
    return rgb.max(axis=2) > 6


def near_edge(mask):
    """Pixels within one pixel of the mask's edge."""
    padded = np.pad(mask, 1, mode="edge")
    edge = np.zeros_like(mask)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            edge |= padded[1 + dy:1 + dy + mask.shape[0], 1 + dx:1 + dx + mask.shape[1]] != mask
    padded = np.pad(edge, 1)
    band = np.zeros_like(edge)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            band |= padded[1 + dy:1 + dy + edge.shape[0], 1 + dx:1 + dx + edge.shape[1]]
    return band


def interior_psnr(svx, reference):
    """The PSNR of the pixels more than a pixel from either picture's edges."""
    keep = ~(near_edge(drawn(svx)) | near_edge(drawn(reference)))
    return psnr(svx[keep], reference[keep])


def misplaced(svx, reference):
    """The share of the reference's drawn pixels where svx draws or leaves empty otherwise,
    more than a pixel from the reference's edges."""
    a, b = drawn(svx), drawn(reference)
    return np.logical_and(a != b, ~near_edge(b)).sum() / max(b.sum(), 1)


def centre(bounds):
    return [0.5 * (bounds[2 * a] + bounds[2 * a + 1]) for a in range(3)]


def plain(mapper, volume, bounds):
    pass


def one_plane(mapper, volume, bounds):
    plane = vtk.vtkPlane()
    plane.SetOrigin(*centre(bounds))
    plane.SetNormal(1.0, 0.3, 0.0)
    mapper.AddClippingPlane(plane)


def two_planes(mapper, volume, bounds):
    one_plane(mapper, volume, bounds)
    plane = vtk.vtkPlane()
    c = centre(bounds)
    plane.SetOrigin(c[0], c[1], c[2] + 0.15 * (bounds[5] - bounds[4]))
    plane.SetNormal(0.0, 0.2, -1.0)
    mapper.AddClippingPlane(plane)


def plane_through_a_moved_volume(mapper, volume, bounds):
    # Turned and shifted; a scaled vtkVolume is not drawn as VTK draws it yet (issue 28, geometry).
    one_plane(mapper, volume, bounds)
    volume.SetOrigin(*centre(bounds))
    volume.RotateZ(25.0)
    volume.RotateX(-10.0)
    volume.SetPosition(3.0, -2.0, 0.0)


def shaded(mapper, volume, bounds):
    # The renderer's headlight, the property's coefficients.
    prop = volume.GetProperty()
    prop.ShadeOn()
    prop.SetAmbient(0.1)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.2)
    prop.SetSpecularPower(10.0)


def light_kit(mapper, volume, bounds):
    shaded(mapper, volume, bounds)


def add_light_kit(renderer):
    kit = vtk.vtkLightKit()
    kit.AddLightsToRenderer(renderer)


light_kit.lights = add_light_kit


def scene_light(mapper, volume, bounds):
    shaded(mapper, volume, bounds)


def add_scene_light(renderer):
    # A white light from the upper left, fixed in the scene, instead of the headlight.
    light = vtk.vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPosition(-100.0, 80.0, 60.0)
    light.SetFocalPoint(0.0, 0.0, 0.0)
    light.SetIntensity(0.9)
    renderer.AddLight(light)


scene_light.lights = add_scene_light


def rotated_and_scaled(mapper, volume, bounds):
    volume.SetOrigin(*centre(bounds))
    volume.RotateZ(25.0)
    volume.RotateX(-10.0)
    volume.SetScale(1.5, 0.8, 1.2)
    volume.SetPosition(3.0, -2.0, 0.0)


def parallel_projection(mapper, volume, bounds):
    pass


parallel_projection.camera = lambda camera: camera.ParallelProjectionOn()


def camera_inside(mapper, volume, bounds):
    pass


camera_inside.dolly = 8.0  # from ResetCamera's distance to an eighth of it: inside the box


def near_plane_through_the_volume(mapper, volume, bounds):
    pass


def through_the_centre(camera):
    # The near plane through the focal point (the volume's centre): its front half is not drawn.
    near, far = camera.GetClippingRange()
    camera.SetClippingRange(camera.GetDistance(), far)


near_plane_through_the_volume.clipping_range = through_the_centre


def cropping(flags):
    def setting(mapper, volume, bounds):
        mapper.CroppingOn()
        fractions = (0.3, 0.7, 0.25, 0.6, 0.2, 0.8)
        mapper.SetCroppingRegionPlanes(*[bounds[2 * (i // 2)] + f * (bounds[2 * (i // 2) + 1] - bounds[2 * (i // 2)])
                                         for i, f in enumerate(fractions)])
        getattr(mapper, "SetCroppingRegionFlagsTo" + flags)()
    return setting


def gradient_opacity(mapper, volume, bounds):
    # Opaque where the values change fast (boundaries), clear where they change slowly.
    gradient = vtk.vtkPiecewiseFunction()
    gradient.AddPoint(0.0, 0.0)
    gradient.AddPoint(5.0, 0.0)
    gradient.AddPoint(40.0, 1.0)
    volume.GetProperty().SetGradientOpacity(gradient)


def blend(mode):
    def setting(mapper, volume, bounds):
        getattr(mapper, "SetBlendModeTo" + mode)()
    return setting


# Settings that change what a sample contributes, not only where (VTK's fixed-point mapper takes
# its gradients at the voxels, 8-bit, svx from the cells' means; maximum and minimum intensity
# draw the extreme value's colour and opacity).
CHANGES_OPACITY = ("gradient opacity", "maximum intensity", "minimum intensity")
# Settings that move the volume or the camera: each mapper samples the volume at other places.
GEOMETRY = ("a clipping plane, the volume moved", "the volume rotated and scaled", "parallel projection",
            "the camera inside the volume", "the near plane through the volume")
# How different from the plain picture a setting's is, at least, in VTK's picture and in svx's
# (PSNR below this; parallel projection changes a picture of a 30-degree view little).
CHANGES_BELOW = {"parallel projection": 40.0}
# Settings that change the colours: the relative check of cutting settings does not apply.
SHADING = ("shaded", "shaded, a light kit", "shaded, a scene light")

# Where VTK's own two mappers agree less, so svx's target is less (the issue's: VTK GPU's
# agreement less 3 dB): shaded ct_engine, where VTK's GPU mapper is 32.4 dB from the fixed-point
# one here (Benchmarks/conformance_benchmark.py).
LEAST_AGREEMENT = {("ct_engine", "shaded"): 29.4, ("ct_engine", "shaded, a scene light"): 28.0}  # GPU: 27.5 dB

SETTINGS = {
    "shaded": shaded,
    "shaded, a light kit": light_kit,
    "shaded, a scene light": scene_light,
    "gradient opacity": gradient_opacity,
    "maximum intensity": blend("MaximumIntensity"),
    "minimum intensity": blend("MinimumIntensity"),
    "a clipping plane": one_plane,
    "two clipping planes": two_planes,
    "a clipping plane, the volume moved": plane_through_a_moved_volume,
    "the volume rotated and scaled": rotated_and_scaled,
    "parallel projection": parallel_projection,
    "the camera inside the volume": camera_inside,
    "the near plane through the volume": near_plane_through_the_volume,
    "cropping, sub-volume": cropping("SubVolume"),
    "cropping, fence": cropping("Fence"),
    "cropping, inverted fence": cropping("InvertedFence"),
    "cropping, cross": cropping("Cross"),
    "cropping, inverted cross": cropping("InvertedCross"),
}


def volumes(name):
    """(name, image, property) of the volumes a setting is tried on."""
    if name == "shaded" and ct_headsq():
        yield ct_headsq()
    if name.startswith("cropping") or name == "minimum intensity":
        box = graded_box()
        yield "graded box", box, ramp_property(box, shade=False, floor=0.01)
    else:
        ball = graded_ball()
        yield "graded ball", ball, ramp_property(ball, shade=False)
    engine = DATA / "ct_engine" / "engine.vti"
    if engine.exists():
        reader = vtk.vtkXMLImageDataReader()
        reader.SetFileName(str(engine))
        reader.Update()
        yield "ct_engine", reader.GetOutput(), ramp_property(reader.GetOutput(), shade=False)


def ct_headsq():
    """(name, image, property) of ct_headsq (spacing 3.2 x 3.2 x 1.5), where ../shared/data holds it."""
    path = DATA / "ct_headsq" / "headsq.mha"
    if not path.exists():
        return None
    reader = vtk.vtkMetaImageReader()
    reader.SetFileName(str(path))
    reader.Update()
    return "ct_headsq", reader.GetOutput(), ramp_property(reader.GetOutput(), shade=False)


def cells_of(points):
    """The same values as the cell data of an image one point larger on each axis, its cells
    centred where the points were."""
    cells = vtk.vtkImageData()
    d, sp, o = points.GetDimensions(), points.GetSpacing(), points.GetOrigin()
    cells.SetDimensions(d[0] + 1, d[1] + 1, d[2] + 1)
    cells.SetSpacing(sp)
    cells.SetOrigin(*[o[a] - 0.5 * sp[a] for a in range(3)])
    cells.GetCellData().SetScalars(points.GetPointData().GetScalars())
    return cells


def test_cell_data_is_drawn_at_the_cells_centres():
    # vtkVolumeMapper's scalar modes: cell data drawn as VTK's fixed-point mapper draws the same
    # values as point data at the cells' centres (VTK's GPU mapper: 43.6 dB here); the default
    # mode takes the cell scalars where there are no point scalars; a named cell array too.
    ball = graded_ball()
    cells = cells_of(ball)
    prop = ramp_property(ball, shade=False)
    reference = render(ball, prop, "fixed point", plain)

    def use_cells(mapper, volume, bounds):
        mapper.SetScalarModeToUseCellData()

    def by_name(mapper, volume, bounds):
        mapper.SetScalarModeToUseCellFieldData()
        mapper.SelectScalarArray("values")

    for setting in (use_cells, plain, by_name):
        agreement = interior_psnr(render(cells, prop, "svx", setting), reference)
        print("cell data, %s: %.1f dB against the fixed-point mapper's point data" % (setting.__name__, agreement))
        assert agreement >= 40.0, (setting.__name__, agreement)


def test_anisotropic_spacing_agrees_with_vtk():
    volume = ct_headsq()
    if volume is None:
        pytest.skip("ct_headsq is not in ../shared/data")
    _, image, prop = volume
    assert max(image.GetSpacing()) > 2.0 * min(image.GetSpacing())
    reference = render(image, prop, "fixed point", plain)
    agreement = interior_psnr(render(image, prop, "svx", plain), reference)
    print("ct_headsq: %.1f dB against VTK's fixed-point mapper away from edges" % agreement)
    assert agreement >= 33.0, agreement


@pytest.mark.parametrize("name", list(SETTINGS))
def test_setting_changes_and_agrees_with_vtk(name):
    for volume_name, image, prop in volumes(name):
        vtk_plain = render(image, prop, "fixed point", plain)
        svx_plain = render(image, prop, "svx", plain)
        vtk_set = render(image, prop, "fixed point", SETTINGS[name])
        svx_set = render(image, prop, "svx", SETTINGS[name])
        label = "%s, %s" % (volume_name, name)
        # The setting matters to VTK's picture, and so to svx's.
        assert psnr(vtk_set, vtk_plain) < CHANGES_BELOW.get(name, 30.0), label
        assert psnr(svx_set, svx_plain) < CHANGES_BELOW.get(name, 30.0), label
        # Both leave the same pixels empty, to a pixel, and draw the rest alike, as without the
        # setting.
        wrong = misplaced(svx_set, vtk_set)
        # (Under a light from the side, "drawn" is also where the light leaves the volume nearly
        # black: VTK's GPU mapper differs from the fixed-point one there as much, 15 %.)
        assert wrong < 0.003 or name in SHADING, (label, wrong)
        agreement, before = interior_psnr(svx_set, vtk_set), interior_psnr(svx_plain, vtk_plain)
        assert agreement >= LEAST_AGREEMENT.get((volume_name, name), 33.0), (label, agreement, before)
        if name not in CHANGES_OPACITY + GEOMETRY + SHADING:
            # Cutting parts away changes nothing in what remains: its agreement stays within 4 dB of
            # the whole picture's (more of the whole picture is nearly opaque rays, which agree best).
            assert agreement >= before - 4.0, (label, agreement, before)
        print("%s: %.1f dB against VTK's fixed-point mapper away from edges (%.1f without the setting; "
              "%.1f dB in all), %.2f %% of pixels misplaced" % (
                  label, agreement, before, psnr(svx_set, vtk_set), 100.0 * wrong))


def test_zoomed_in_the_input_level_draws_the_inputs_voxels():
    # Zoomed in 4x, level-1 cells project to several pixels: the mapper draws the input level
    # beneath them, the input's voxels as VTK draws them; without it, level 1's cells show.
    engine = DATA / "ct_engine" / "engine.vti"
    if not engine.exists():
        pytest.skip("ct_engine is not in ../shared/data")
    reader = vtk.vtkXMLImageDataReader()
    reader.SetFileName(str(engine))
    reader.Update()
    image = reader.GetOutput()
    prop = ramp_property(image, shade=False)

    def split_levels_only(mapper, volume, bounds):
        mapper.SetInputLevel(False)

    reference = render(image, prop, "fixed point", plain, zoom=4.0)
    with_input = interior_psnr(render(image, prop, "svx", plain, zoom=4.0), reference)
    without = interior_psnr(render(image, prop, "svx", split_levels_only, zoom=4.0), reference)
    print("ct_engine zoomed in 4x: %.1f dB against VTK's fixed-point mapper with the input level, %.1f without"
          % (with_input, without))
    assert with_input >= 33.0 and with_input >= without + 3.0, (with_input, without)


def test_gradient_opacity_disabled_or_in_every_reconstruction():
    image = graded_ball()
    prop = ramp_property(image, shade=True)
    plain_svx = render(image, prop, "svx", plain)

    def disabled(mapper, volume, bounds):
        gradient_opacity(mapper, volume, bounds)
        volume.GetProperty().DisableGradientOpacityOn()

    assert np.array_equal(render(image, prop, "svx", disabled), plain_svx)
    prop.DisableGradientOpacityOff()
    # The paper's constant cells and shaded frames take it too.
    for reconstruction in ("Constant", "Smooth"):
        def without(mapper, volume, bounds, r=reconstruction):
            getattr(mapper, "SetSplitReconstructionTo" + r)()
            volume.GetProperty().SetGradientOpacity(vtk.vtkPiecewiseFunction())  # 1 everywhere

        def with_it(mapper, volume, bounds, r=reconstruction):
            getattr(mapper, "SetSplitReconstructionTo" + r)()
            gradient_opacity(mapper, volume, bounds)

        a, b = render(image, prop, "svx", without), render(image, prop, "svx", with_it)
        assert psnr(a, b) < 30.0, reconstruction


@pytest.mark.parametrize("mode", ["AverageIntensity", "Additive"])
def test_average_and_additive_agree_with_vtks_gpu_mapper(mode):
    # VTK's fixed-point mapper draws neither; its GPU mapper (here on Mesa) is the reference.
    ball = graded_ball()
    prop = ramp_property(ball, shade=False)
    drawn_by_gpu = render(ball, prop, "gpu", blend(mode))
    if not drawn(drawn_by_gpu).any():
        pytest.skip("VTK's GPU mapper draws nothing here")
    svx = render(ball, prop, "svx", blend(mode))
    agreement = interior_psnr(svx, drawn_by_gpu)
    print("graded ball, %s: %.1f dB against VTK's GPU mapper" % (mode, agreement))
    assert agreement >= 40.0, agreement
    assert psnr(svx, render(ball, prop, "svx", plain)) < 30.0, "the blend mode changes the picture"


@pytest.mark.parametrize("shade", [False, True])
def test_isosurfaces_agree_with_vtks_gpu_mapper(shade):
    # Two of the graded ball's level sets (a sphere inside a sphere), unshaded and under the
    # headlight; VTK's fixed-point mapper does not draw isosurfaces, its GPU mapper (here on
    # Mesa) is the reference.
    ball = graded_ball()
    prop = ramp_property(ball, shade=shade)

    def isosurfaces(mapper, volume, bounds):
        mapper.SetBlendModeToIsoSurface()
        volume.GetProperty().GetIsoSurfaceValues().SetValue(0, 200.0)
        volume.GetProperty().GetIsoSurfaceValues().SetValue(1, 120.0)

    drawn_by_gpu = render(ball, prop, "gpu", isosurfaces)
    if not drawn(drawn_by_gpu).any():
        pytest.skip("VTK's GPU mapper draws no isosurface here")
    svx = render(ball, prop, "svx", isosurfaces)
    agreement = interior_psnr(svx, drawn_by_gpu)
    print("graded ball, two isosurfaces%s: %.1f dB against VTK's GPU mapper, %.2f %% misplaced" % (
        ", shaded" if shade else "", agreement, 100.0 * misplaced(svx, drawn_by_gpu)))
    assert agreement >= 33.0, agreement
    assert misplaced(svx, drawn_by_gpu) < 0.01


def test_blend_mode_changed_between_frames():
    """The brick cache's visibility follows the blend mode: maximum intensity after composite
    frames (whose cut left transparent bricks out) equals it drawn first; an unknown mode is a
    VTK error and no picture."""
    image = graded_box(200)
    prop = ramp_property(image, shade=False)
    prop.GetScalarOpacity().AddPoint(120.0, 0.0)  # values below 120 clear: whole bricks left out
    first = render(image, prop, "svx", blend("MaximumIntensity"))
    kept = {}

    def composite_then_maximum(mapper, volume, bounds):
        kept["mapper"] = mapper

    composite = render(image, prop, "svx", composite_then_maximum)
    assert psnr(composite, first) < 30.0
    mapper = kept["mapper"]
    mapper.SetBlendModeToMaximumIntensity()
    window = window_for_the_tests()
    window.Render()
    assert np.array_equal(read_window(window), first)
    errors = []
    mapper.AddObserver("ErrorEvent", lambda caller, event: errors.append(event))
    mapper.SetBlendMode(99)  # no blend mode VTK defines
    window.Render()
    assert errors and not drawn(read_window(window)).any()


def test_bricks_clipped_away_are_not_in_the_cut():
    image = graded_box(200)
    prop = ramp_property(image, shade=False, floor=0.01)
    cut = {}

    def record(name, setting):
        def wrapped(mapper, volume, bounds):
            setting(mapper, volume, bounds)
            cut[name] = mapper
        return wrapped

    render(image, prop, "svx", record("plain", plain))
    render(image, prop, "svx", record("plane", one_plane))
    render(image, prop, "svx", record("sub-volume", cropping("SubVolume")))
    whole = cut["plain"].GetLastCutBricks()
    assert whole >= 8
    assert cut["plane"].GetLastCutBricks() < 0.8 * whole
    assert cut["sub-volume"].GetLastCutBricks() < 0.5 * whole


def test_more_clipping_planes_than_the_mapper_takes_is_an_error():
    image = graded_ball()
    prop = ramp_property(image, shade=False)
    errors = []

    def too_many(mapper, volume, bounds):
        for i in range(17):
            plane = vtk.vtkPlane()
            plane.SetOrigin(*centre(bounds))
            plane.SetNormal(1.0, 0.01 * i, 0.0)
            mapper.AddClippingPlane(plane)
        mapper.AddObserver("ErrorEvent", lambda caller, event: errors.append(event))

    rgb = render(image, prop, "svx", too_many)
    assert errors, "no VTK error for 17 clipping planes"
    assert not drawn(rgb).any(), "a picture drawn without all its clipping planes"
