"""vtkSplitVoxelVolumeMapper from Python: headless and in an OpenGL window (run under xvfb-run).

A ball of known radius gives analytic silhouettes; a committed baseline image at an odd window
size guards the whole shaded picture. SVX_WRITE_BASELINES=1 rewrites the baseline instead.
"""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest
import vtk
from vtkmodules.util import numpy_support

import splitvoxel

BASELINES = pathlib.Path(__file__).resolve().parent.parent / "Baselines"
SVX = os.environ.get("SVX_BIN", "svx")  # its compare command: OpenImageIO's figures
N = 64
RADIUS = 20.0
CENTRE = 31.5  # voxel centres at 0..63


def image_from(values):
    image = vtk.vtkImageData()
    nz, ny, nx = values.shape
    image.SetDimensions(nx, ny, nz)
    array = numpy_support.numpy_to_vtk(values.ravel(), deep=True)
    array.SetName("values")
    image.GetPointData().SetScalars(array)
    return image


def ball_labels():
    z, y, x = np.indices((N, N, N))
    inside = (x - CENTRE) ** 2 + (y - CENTRE) ** 2 + (z - CENTRE) ** 2 < RADIUS**2
    return np.where(inside, 200, 0).astype(np.uint8)


def shapes_labels():
    """A ball, a box and a cylinder with labels 1, 2 and 3."""
    z, y, x = np.indices((N, N, N)) + 0.5
    labels = np.zeros((N, N, N), np.uint8)
    labels[(x - 22) ** 2 + (y - 40) ** 2 + (z - 30) ** 2 < 14**2] = 1
    labels[(abs(x - 44) < 10) & (abs(y - 20) < 8) & (abs(z - 34) < 16)] = 2
    labels[((x - 42) ** 2 + (y - 46) ** 2 < 6**2) & (abs(z - 24) < 18)] = 3
    return labels


def label_property(colours, shade):
    colour = vtk.vtkColorTransferFunction()
    opacity = vtk.vtkPiecewiseFunction()
    colour.AddRGBPoint(0, 0, 0, 0)
    opacity.AddPoint(0, 0)
    for label, rgb in colours.items():
        colour.AddRGBPoint(label, *rgb)
        opacity.AddPoint(label, 1.0)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetShade(shade)
    return prop


def scene(values, prop, kind="labels"):
    mapper = splitvoxel.vtkSplitVoxelVolumeMapper()
    mapper.SetInputData(image_from(values))
    if kind == "labels":
        mapper.SetInputKindToLabels()
    else:
        mapper.SetInputKindToIntensity()
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtk.vtkRenderer()
    renderer.AddVolume(volume)
    return mapper, volume, renderer


def parallel_view(renderer, scale=30.0):
    camera = renderer.GetActiveCamera()
    camera.ParallelProjectionOn()
    camera.SetParallelScale(scale)
    camera.SetFocalPoint(CENTRE, CENTRE, CENTRE)
    camera.SetPosition(CENTRE, CENTRE, CENTRE + 200)
    camera.SetViewUp(0, 1, 0)
    renderer.ResetCameraClippingRange(0, N, 0, N, 0, N)


def headless(mapper, renderer, volume, width, height):
    out = vtk.vtkImageData()
    assert mapper.RenderToImage(renderer, volume, width, height, out)
    rgba = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("RGBA")).reshape(height, width, 4)
    hits = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("HitValue")).reshape(height, width)
    return rgba, hits


def disc(width, height, scale=30.0):
    """Pixels whose centre sees the ball, for parallel_view."""
    per_pixel = 2 * scale / height
    px = (np.arange(width) + 0.5 - width / 2) * per_pixel
    py = (np.arange(height) + 0.5 - height / 2) * per_pixel
    return px[None, :] ** 2 + py[:, None] ** 2 < RADIUS**2


def iou(a, b):
    return np.logical_and(a, b).sum() / np.logical_or(a, b).sum()


def window_pixels(renderer, width, height):
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    window.SetSize(width, height)
    window.Render()
    return window, read_window(window)


def read_window(window):
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    width, height, _ = grab.GetOutput().GetDimensions()
    rgb = numpy_support.vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())
    return rgb.reshape(height, width, -1)[:, :, :3].astype(float)


def test_silhouette_colour_and_hit_values_headless():
    mapper, volume, renderer = scene(ball_labels(), label_property({200: (1.0, 0.5, 0.25)}, shade=False))
    parallel_view(renderer)
    for mode in ("Split", "Nearest", "Linear"):
        getattr(mapper, "SetReconstructionModeTo" + mode)()
        rgba, hits = headless(mapper, renderer, volume, 201, 150)
        overlap = iou(rgba[:, :, 3] >= 0.5, disc(201, 150))
        assert overlap > 0.97, (mode, overlap)
    mapper.SetReconstructionModeToSplit()
    rgba, hits = headless(mapper, renderer, volume, 201, 150)
    inner = disc(201, 150) & ~np.isnan(hits)
    assert inner.sum() > 0.9 * disc(201, 150).sum()
    # Shading off: an opaque label shows its colour exactly; it is the value the rays hit.
    assert np.allclose(rgba[75, 100], [1.0, 0.5, 0.25, 1.0], atol=1e-3)
    assert np.all(hits[inner] == 200)
    assert np.all(rgba[~disc(201, 150, scale=30.0 * RADIUS / (RADIUS + 3))][:, 3] < 1e-3)
    assert mapper.GetLastCutBricks() >= 1 and mapper.GetLastCutCells() > 0


def test_input_kind_by_name():
    mapper = splitvoxel.vtkSplitVoxelVolumeMapper()
    assert mapper.GetInputKind() == mapper.INTENSITY
    mapper.SetInputKindToLabels()
    assert mapper.GetInputKind() == mapper.LABELS
    mapper.SetInputKindToIntensity()
    assert mapper.GetInputKind() == mapper.INTENSITY


def test_same_image_for_any_number_of_threads():
    prop = label_property({1: (0.9, 0.3, 0.2), 2: (0.2, 0.8, 0.3), 3: (0.3, 0.4, 0.9)}, shade=True)
    prop.GetScalarOpacity().AddPoint(2, 0.05)  # a translucent box
    mapper, volume, renderer = scene(shapes_labels(), prop)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Azimuth(35)
    renderer.GetActiveCamera().Elevation(25)
    images = []
    for threads in (1, 2, 3):
        mapper.SetNumberOfThreads(threads)
        images.append(headless(mapper, renderer, volume, 161, 120)[0])
    assert np.array_equal(images[0], images[1]) and np.array_equal(images[0], images[2])


def test_transfer_function_edits_without_reconversion():
    prop = label_property({200: (1.0, 0.0, 0.0)}, shade=False)
    mapper, volume, renderer = scene(ball_labels(), prop)
    parallel_view(renderer)
    rgba, _ = headless(mapper, renderer, volume, 64, 48)
    converted = mapper.GetSplitVoxelInput()
    assert np.allclose(rgba[24, 32], [1, 0, 0, 1], atol=1e-3)
    prop.GetRGBTransferFunction().AddRGBPoint(200, 0.0, 0.0, 1.0)
    rgba, _ = headless(mapper, renderer, volume, 64, 48)
    assert np.allclose(rgba[24, 32], [0, 0, 1, 1], atol=1e-3)
    assert mapper.GetSplitVoxelInput() is converted
    # A low opacity per unit distance: the ball turns translucent, 1 - (1 - a)^chord at its centre.
    prop.GetScalarOpacity().AddPoint(200, 0.02)
    rgba, _ = headless(mapper, renderer, volume, 64, 48)
    chord = 2 * RADIUS
    expected = 1 - np.exp(np.log(1 - 0.02) * chord)
    assert abs(rgba[24, 32, 3] - expected) < 0.02, (rgba[24, 32, 3], expected)


def test_window_shows_the_headless_image():
    mapper, volume, renderer = scene(ball_labels(), label_property({200: (1.0, 0.5, 0.25)}, shade=False))
    parallel_view(renderer)
    _, shown = window_pixels(renderer, 121, 90)
    rgba, _ = headless(mapper, renderer, volume, 121, 90)
    inner = disc(121, 90, scale=30.0 * RADIUS / (RADIUS - 2))
    outer = ~disc(121, 90, scale=30.0 * RADIUS / (RADIUS + 2))
    assert np.abs(shown[inner] - 255 * rgba[inner][:, :3]).max() <= 2
    assert np.abs(shown[outer]).max() <= 2


def test_baseline_image_at_an_odd_window_size(tmp_path):
    prop = label_property({1: (0.9, 0.3, 0.2), 2: (0.2, 0.8, 0.3), 3: (0.3, 0.4, 0.9)}, shade=True)
    prop.GetScalarOpacity().AddPoint(2, 0.05)
    mapper, volume, renderer = scene(shapes_labels(), prop)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Azimuth(35)
    renderer.GetActiveCamera().Elevation(25)
    renderer.GetActiveCamera().OrthogonalizeViewUp()
    renderer.GetActiveCamera().Zoom(1.6)
    _, shown = window_pixels(renderer, 301, 300)
    baseline = BASELINES / "mapper_shapes_301x300.png"
    if os.environ.get("SVX_WRITE_BASELINES"):
        BASELINES.mkdir(exist_ok=True)
        write_png(shown, baseline)
    # The volume covers a good part of the window...
    assert (shown.max(axis=2) > 10).mean() > 0.2
    # ...and nearly every pixel matches, as OpenImageIO compares them.
    write_png(shown, tmp_path / "shown.png")
    compared = subprocess.run([SVX, "compare", str(baseline), str(tmp_path / "shown.png"), "--threshold", "8",
                               "--json"], capture_output=True, text=True)
    assert compared.returncode == 0, compared.stderr
    difference = json.loads(compared.stdout)
    assert (difference["width"], difference["height"]) == (301, 300)
    assert difference["fraction_over"] < 0.002, difference
    assert difference["psnr_db"] is None or difference["psnr_db"] > 40.0, difference


def write_png(rgb, path):
    image = vtk.vtkImageData()
    height, width, _ = rgb.shape
    image.SetDimensions(width, height, 1)
    array = numpy_support.numpy_to_vtk(rgb.reshape(-1, 3).astype(np.uint8), deep=True)
    image.GetPointData().SetScalars(array)
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(str(path))
    writer.SetInputData(image)
    writer.Write()


def test_bad_input_gives_a_clear_error():
    mapper = splitvoxel.vtkSplitVoxelVolumeMapper()
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(vtk.vtkVolumeProperty())
    renderer = vtk.vtkRenderer()
    renderer.AddVolume(volume)
    errors = []
    mapper.AddObserver("ErrorEvent", lambda *args: errors.append(args))
    assert not mapper.RenderToImage(renderer, volume, 8, 8, vtk.vtkImageData())
    assert errors
    errors.clear()
    assert not mapper.RenderToImage(renderer, volume, 8, 8, None)
    assert errors
    # A level the volume does not have: an error, not an abort.
    mapper.SetInputData(image_from(ball_labels()))
    mapper.SetLevel(5)
    errors.clear()
    assert not mapper.RenderToImage(renderer, volume, 8, 8, vtk.vtkImageData())
    assert errors


def smooth_ball():
    """An intensity ball whose value falls off smoothly from 220 at the centre (a blurred sphere,
    as a scan shows one), with a sharp rim at RADIUS onto a background of 10."""
    z, y, x = np.indices((N, N, N))
    r = np.sqrt((x - CENTRE) ** 2 + (y - CENTRE) ** 2 + (z - CENTRE) ** 2)
    values = np.where(r < RADIUS, 220.0 - 120.0 * (r / RADIUS) ** 2, 10.0)
    return values.round().astype(np.uint8)


def intensity_property():
    colour = vtk.vtkColorTransferFunction()
    colour.AddRGBPoint(0, 0.2, 0.2, 0.6)
    colour.AddRGBPoint(120, 0.9, 0.5, 0.2)
    colour.AddRGBPoint(220, 1.0, 1.0, 0.9)
    opacity = vtk.vtkPiecewiseFunction()
    opacity.AddPoint(0, 0.0)
    opacity.AddPoint(60, 0.0)
    opacity.AddPoint(220, 0.08)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.ShadeOn()
    return prop


def test_smooth_reconstruction_is_closer_to_the_input_than_constant_cells():
    """The smooth field (interpolated between cells, never across a plane, gradient shading)
    against the paper's constant cells, both at level 1 (cells of 2^3 voxels), measured against
    the input itself (level 0 of the trilinear pyramid), and the options each read back."""
    mapper, volume, renderer = scene(smooth_ball(), intensity_property(), kind="intensity")
    parallel_view(renderer)
    mapper.SetReconstructionModeToLinear()
    mapper.SetLevel(0)
    reference, _ = headless(mapper, renderer, volume, 120, 90)
    mapper.SetReconstructionModeToSplit()
    mapper.SetLevel(1)

    def error():
        rgba, _ = headless(mapper, renderer, volume, 120, 90)
        return float(np.sqrt(np.mean((rgba[:, :, :3] - reference[:, :, :3]) ** 2)))

    assert mapper.GetSplitReconstruction() == mapper.SMOOTH
    assert mapper.GetSplitShading() == mapper.GRADIENT_SHADING
    smooth = error()
    mapper.SetSplitReconstructionToConstant()
    mapper.SetSplitShadingToPaper()
    mapper.SetEdgeWidth(0.0)
    paper = error()
    assert mapper.GetEdgeWidth() == 0.0
    print("rms error smooth %.4f, paper %.4f" % (smooth, paper))
    assert smooth < 0.7 * paper, (smooth, paper)


def test_interactive_frames_use_constant_cells():
    """While the window asks for interactive rates, split levels are drawn with constant cells,
    plane shading and sharp planes, at the interactive tolerance and image-sampling threshold;
    the still frame after it is the smooth field again, a ray per pixel."""
    mapper, volume, renderer = scene(smooth_ball(), intensity_property(), kind="intensity")
    parallel_view(renderer)
    window, still = window_pixels(renderer, 121, 90)
    window.SetDesiredUpdateRate(30.0)
    window.Render()
    moving = read_window(window)
    window.SetDesiredUpdateRate(0.0001)
    window.Render()
    assert np.array_equal(read_window(window), still)
    smooth, _ = headless(mapper, renderer, volume, 121, 90)
    mapper.SetSplitReconstructionToConstant()
    mapper.SetSplitShadingToPlanes()
    mapper.SetEdgeWidth(0.0)
    mapper.SetPixelTolerance(mapper.GetInteractiveToleranceFactor())
    mapper.SetImageSampleThreshold(mapper.GetInteractiveImageSampleThreshold())
    constant, _ = headless(mapper, renderer, volume, 121, 90)
    rms = lambda shown, rgba: float(np.sqrt(np.mean((shown - 255 * rgba[:, :, :3]) ** 2)))
    # Each window frame is the headless image of its settings (up to the texture's filtering,
    # which blends the rows where a constant cell's sharp edge crosses a pixel: about 2 of 255
    # here, against 0.9 for the smooth field), and far from the other's.
    assert rms(still, smooth) < 2.5 and rms(moving, constant) < 2.5, (rms(still, smooth), rms(moving, constant))
    assert rms(still, constant) > 3.0 * rms(still, smooth)
    assert rms(moving, smooth) > 3.0 * rms(moving, constant)


def test_memory_budget_progressive_frames_and_coarsening():
    """Under an interactor, frames draw what the brick cache holds and the mapper asks for more
    until the cut is complete; the complete window frame is the one a waiting frame draws. A
    budget too small for the cut coarsens it, with one warning."""
    converter = splitvoxel.vtkSplitVoxelConverter()
    converter.SetInputData(image_from(smooth_ball()))
    converter.SetKind(splitvoxel.vtkSplitVoxelConverter.INTENSITY)
    converter.SetBrickSize(4)  # 8^3 bricks at level 1
    converter.Update()

    def converted_scene():
        mapper, volume, renderer = scene(smooth_ball(), intensity_property(), kind="intensity")
        mapper.SetInputConnection(converter.GetOutputPort())
        parallel_view(renderer)
        return mapper, volume, renderer

    mapper, volume, renderer = converted_scene()
    assert mapper.GetMemoryBudget() >= 1
    _, complete = window_pixels(renderer, 121, 90)
    assert mapper.GetLastComplete() and mapper.GetLastFramesUntilComplete() == 1

    mapper2, volume2, renderer2 = converted_scene()
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer2)
    window.SetSize(121, 90)
    interactor = vtk.vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    interactor.Initialize()
    window.Render()
    first_complete = mapper2.GetLastComplete()
    missing = mapper2.GetLastBricksMissing()
    import time
    deadline = time.time() + 60
    while not mapper2.GetLastComplete() and time.time() < deadline:
        interactor.ProcessEvents()
        time.sleep(0.005)
    assert not first_complete and missing > 0, "a cold cache draws ancestors first"
    assert mapper2.GetLastComplete(), "the interactor's timer brought the complete cut"
    assert mapper2.GetLastFramesUntilComplete() > 1
    assert np.array_equal(read_window(window), complete)

    # A budget of 1 MiB holds about 380 of these slots, where a ball twice as large needs
    # thousands: the cut is coarsened, drawn, and said once.
    big = np.repeat(np.repeat(np.repeat(smooth_ball(), 2, axis=0), 2, axis=1), 2, axis=2)
    converter.SetInputData(image_from(big))
    mapper, volume, renderer = converted_scene()
    parallel_view(renderer, scale=60.0)
    renderer.GetActiveCamera().SetFocalPoint(2 * CENTRE, 2 * CENTRE, 2 * CENTRE)
    renderer.GetActiveCamera().SetPosition(2 * CENTRE, 2 * CENTRE, 2 * CENTRE + 400)
    renderer.ResetCameraClippingRange(0, 2 * N, 0, 2 * N, 0, 2 * N)
    errors = vtk.vtkStringOutputWindow()
    previous = vtk.vtkOutputWindow.GetInstance()
    vtk.vtkOutputWindow.SetInstance(errors)
    try:
        mapper.SetMemoryBudget(1)
        rgba, _ = headless(mapper, renderer, volume, 121, 90)
        headless(mapper, renderer, volume, 121, 90)
    finally:
        vtk.vtkOutputWindow.SetInstance(previous)
    assert mapper.GetLastCoarsened() and mapper.GetLastComplete()
    assert mapper.GetBudgetBytes() == 1 << 20 and mapper.GetResidentBytesPeak() <= 1 << 20
    assert mapper.GetLastPixelTolerance() > mapper.GetPixelTolerance()
    assert errors.GetOutput().count("does not fit the memory budget") == 1, errors.GetOutput()
    assert rgba[:, :, 3].max() > 0.5, "the coarse cut still shows the ball"


def test_backends_draw_the_same_picture_or_say_why_not():
    """Backend: the CPU says so and uploads nothing; Auto runs on CUDA where there is a device
    (the CPU's picture within 1/255, the bricks uploaded once) and on the CPU otherwise (the same
    picture); CUDA without a device, or in a build without CUDA, is an error and draws nothing."""
    prop = label_property({1: (0.9, 0.3, 0.2), 2: (0.2, 0.8, 0.3), 3: (0.3, 0.4, 0.9)}, shade=True)
    mapper, volume, renderer = scene(shapes_labels(), prop)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Azimuth(35)
    assert mapper.GetBackend() == mapper.AUTO_BACKEND
    mapper.SetBackendToCPU()
    cpu = headless(mapper, renderer, volume, 120, 90)[0].copy()
    assert mapper.GetLastBackend() == "cpu" and mapper.GetLastBytesUploaded() == 0
    mapper.SetBackendToAuto()
    auto = headless(mapper, renderer, volume, 120, 90)[0].copy()
    if mapper.GetLastBackend() == "cpu":
        assert np.array_equal(cpu, auto)
        mapper.SetBackendToCUDA()
        errors = []
        mapper.AddObserver("ErrorEvent", lambda *args: errors.append(args))
        assert not mapper.RenderToImage(renderer, volume, 120, 90, vtk.vtkImageData())
        assert errors
    else:
        assert mapper.GetLastBackend() == "cuda" and mapper.GetLastBytesUploaded() > 0
        assert np.abs(cpu - auto).max() <= 1.0 / 255.0
        headless(mapper, renderer, volume, 120, 90)
        assert mapper.GetLastBytesUploaded() == 0, "nothing changed: nothing sent again"
