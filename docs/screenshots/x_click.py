"""x_click.py X Y [X Y ...]: left clicks at these screen positions of $DISPLAY (XTest), 1.5 s
apart: opening a menu and a panel of a GUI on a screen nobody sits at."""

import ctypes
import sys
import time

x11 = ctypes.cdll.LoadLibrary("libX11.so.6")
xtest = ctypes.cdll.LoadLibrary("libXtst.so.6")
x11.XOpenDisplay.restype = ctypes.c_void_p
display = ctypes.c_void_p(x11.XOpenDisplay(None))
if not display.value:
    sys.exit("x_click.py: cannot open the display")
points = [int(v) for v in sys.argv[1:]]
for x, y in zip(points[0::2], points[1::2]):
    xtest.XTestFakeMotionEvent(display, -1, x, y, 0)
    x11.XFlush(display)
    time.sleep(0.3)
    xtest.XTestFakeButtonEvent(display, 1, 1, 0)
    xtest.XTestFakeButtonEvent(display, 1, 0, 0)
    x11.XFlush(display)
    time.sleep(1.5)
x11.XCloseDisplay(display)
