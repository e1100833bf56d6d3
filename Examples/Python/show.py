"""show(window, png): the examples' last step. With a PNG name, draw the window offscreen and
save it there; without, open it with an interactor (turn it with the mouse; q quits)."""

import os
import sys

import vtk

# Debian's VTK draws through X, offscreen too: without a display it would abort.
if not os.environ.get("DISPLAY"):
    sys.exit("no X display (DISPLAY is not set); VTK draws through X even offscreen: run it under xvfb-run -a")


def show(window, png=None, interactor=None):
    if png:
        window.SetOffScreenRendering(1)
        window.Render()
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(window)
        writer = vtk.vtkPNGWriter()
        writer.SetInputConnection(grab.GetOutputPort())
        writer.SetFileName(png)
        writer.Write()
        print("wrote", png)
        return
    interactor = interactor or vtk.vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    window.Render()
    interactor.Start()
