"""x_input.py ACTION ...: drives the GUI on $DISPLAY through XTest, as a person at it would, for
screenshots and GUI checks on a screen nobody sits at. Actions, run in order:

  click X Y            left click at a screen position
  double X Y           left double click
  drag X1 Y1 X2 Y2 [SECONDS [BUTTON]]
                       press at the first position, move to the second in small steps over
                       SECONDS (default 1), release there; BUTTON 1 left (default), 2, 3 right
  hold X1 Y1 X2 Y2 [SECONDS [BUTTON]]
                       the same, but leaves the button pressed (a 'release' action ends it)
  release [BUTTON]     releases a button pressed by 'hold'
  scroll X Y STEPS     turns the mouse wheel over a position: STEPS down, or up if negative
  key NAME             presses and releases a key by its X keysym name (Return, Escape, Tab,
                       ctrl+o, ctrl+space: modifiers joined with +)
  type TEXT            types TEXT (letters, digits and the punctuation of file paths)
  sleep SECONDS        waits

Each click, key and typed text waits 1.5 s afterwards for the GUI to answer."""

import ctypes
import sys
import time

x11 = ctypes.cdll.LoadLibrary("libX11.so.6")
xtest = ctypes.cdll.LoadLibrary("libXtst.so.6")
x11.XOpenDisplay.restype = ctypes.c_void_p
x11.XStringToKeysym.restype = ctypes.c_ulong
x11.XStringToKeysym.argtypes = [ctypes.c_char_p]
x11.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
display = ctypes.c_void_p(x11.XOpenDisplay(None))
if not display.value:
    sys.exit("x_input.py: cannot open the display")

MODIFIERS = {"ctrl": "Control_L", "shift": "Shift_L", "alt": "Alt_L"}
# Characters of a path whose keysym name is not the character itself; True: needs Shift.
PUNCTUATION = {"/": ("slash", False), ".": ("period", False), "-": ("minus", False),
               "_": ("underscore", True), " ": ("space", False), ":": ("colon", True),
               ",": ("comma", False), "=": ("equal", False), "+": ("plus", True)}


def flush(pause=0.0):
    x11.XFlush(display)
    if pause:
        time.sleep(pause)


def move(x, y):
    xtest.XTestFakeMotionEvent(display, -1, int(x), int(y), 0)
    flush(0.05)


def button(number, down):
    xtest.XTestFakeButtonEvent(display, int(number), 1 if down else 0, 0)
    flush(0.05)


def keycode(name):
    symbol = x11.XStringToKeysym(name.encode())
    if not symbol:
        sys.exit(f"x_input.py: no key named {name!r}")
    return x11.XKeysymToKeycode(display, symbol)


def key(names, shift=False):
    codes = [keycode(MODIFIERS.get(name, name)) for name in names.split("+")]
    if shift:
        codes.insert(0, keycode("Shift_L"))
    for code in codes:
        xtest.XTestFakeKeyEvent(display, code, 1, 0)
    for code in reversed(codes):
        xtest.XTestFakeKeyEvent(display, code, 0, 0)
    flush(0.03)


def stroke(x1, y1, x2, y2, seconds, number, release):
    move(x1, y1)
    button(number, True)
    steps = max(1, int(float(seconds) / 0.05))
    for step in range(1, steps + 1):
        move(x1 + (x2 - x1) * step / steps, y1 + (y2 - y1) * step / steps)
    if release:
        button(number, False)


def run(args):
    while args:
        action, args = args[0], args[1:]
        if action in ("click", "double"):
            x, y, args = int(args[0]), int(args[1]), args[2:]
            move(x, y)
            for _ in range(2 if action == "double" else 1):
                button(1, True)
                button(1, False)
            flush(1.5)
        elif action in ("drag", "hold"):
            values = [float(v) for v in args[:4]]
            args = args[4:]
            seconds = float(args.pop(0)) if args and args[0].replace(".", "").isdigit() else 1.0
            number = int(args.pop(0)) if args and args[0].isdigit() else 1
            stroke(*values, seconds, number, action == "drag")
            flush(0.5)
        elif action == "release":
            number = int(args.pop(0)) if args and args[0].isdigit() else 1
            button(number, False)
            flush(0.5)
        elif action == "scroll":
            x, y, steps, args = int(args[0]), int(args[1]), int(args[2]), args[3:]
            move(x, y)
            for _ in range(abs(steps)):
                button(5 if steps > 0 else 4, True)
                button(5 if steps > 0 else 4, False)
            flush(1.0)
        elif action == "key":
            key(args.pop(0))
            flush(1.5)
        elif action == "type":
            for character in args.pop(0):
                if character.isalnum():
                    key(character.lower(), shift=character.isupper())
                elif character in PUNCTUATION:
                    name, shift = PUNCTUATION[character]
                    key(name, shift)
                else:
                    sys.exit(f"x_input.py: cannot type {character!r}")
            flush(1.5)
        elif action == "sleep":
            time.sleep(float(args.pop(0)))
        else:
            sys.exit(f"x_input.py: unknown action {action!r}")


run(sys.argv[1:])
x11.XCloseDisplay(display)
