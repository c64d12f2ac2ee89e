#!/usr/bin/env python3
"""Input latency of a running viewer, end to end, on the X display it shows on (Xvfb, no window
manager, so the window's top-left corner is the screen's): types key 1 (the directional light on
or off) through XTest, then reads the middle of the window back from the X server until it changes.
Prints each key's latency and the median, in ms: the X event, the viewer's frame and its present.

    tools/viewer_input_latency.py WxH [KEYS] [PAUSE_S]   (KEYS 20, PAUSE_S 0.5 between them)

Only Python's ctypes and the X libraries: libX11 and libXtst. Figures: BENCHMARKS.md (the viewer
at rest).
"""
import ctypes
import statistics
import sys
import time


class XImage(ctypes.Structure):
    # The leading fields of Xlib's XImage, as far as the pixel data and its row length.
    _fields_ = [("width", ctypes.c_int), ("height", ctypes.c_int), ("xoffset", ctypes.c_int),
                ("format", ctypes.c_int), ("data", ctypes.c_void_p), ("byte_order", ctypes.c_int),
                ("bitmap_unit", ctypes.c_int), ("bitmap_bit_order", ctypes.c_int),
                ("bitmap_pad", ctypes.c_int), ("depth", ctypes.c_int), ("bytes_per_line", ctypes.c_int),
                ("bits_per_pixel", ctypes.c_int)]


ZPIXMAP = 2
ALL_PLANES = ctypes.c_ulong(0xFFFFFFFF)
XK_1 = 0x31
PATCH = 48  # pixels a side, read at the window's centre: small, so that a read is quick


def main():
    width, height = (int(v) for v in sys.argv[1].split("x"))
    keys = int(sys.argv[2]) if len(sys.argv) > 2 else 20
    pause = float(sys.argv[3]) if len(sys.argv) > 3 else 0.5
    x11 = ctypes.CDLL("libX11.so.6")
    xtst = ctypes.CDLL("libXtst.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XDefaultRootWindow.restype = ctypes.c_ulong
    x11.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
    x11.XGetImage.restype = ctypes.POINTER(XImage)
    x11.XGetImage.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_int, ctypes.c_uint,
                              ctypes.c_uint, ctypes.c_ulong, ctypes.c_int]
    x11.XKeysymToKeycode.argtypes = [ctypes.c_void_p, ctypes.c_ulong]
    x11.XFlush.argtypes = [ctypes.c_void_p]
    xtst.XTestFakeKeyEvent.argtypes = [ctypes.c_void_p, ctypes.c_uint, ctypes.c_int, ctypes.c_ulong]
    display = x11.XOpenDisplay(None)
    if not display:
        sys.exit("cannot open the X display")
    root = x11.XDefaultRootWindow(display)
    keycode = x11.XKeysymToKeycode(display, XK_1)
    left, top = (width - PATCH) // 2, (height - PATCH) // 2

    def patch():
        image = x11.XGetImage(display, root, left, top, PATCH, PATCH, ALL_PLANES, ZPIXMAP).contents
        return ctypes.string_at(image.data, image.bytes_per_line * image.height)  # leaks 9 KiB a read

    latencies = []
    for _ in range(keys):
        before = patch()
        sent = time.perf_counter()
        xtst.XTestFakeKeyEvent(display, keycode, 1, 0)
        xtst.XTestFakeKeyEvent(display, keycode, 0, 0)
        x11.XFlush(display)
        while patch() == before:
            if time.perf_counter() - sent > 5.0:
                sys.exit("the picture did not change within 5 s of the key")
        latencies.append((time.perf_counter() - sent) * 1000.0)
        time.sleep(pause)
    print(" ".join(f"{ms:.1f}" for ms in latencies))
    print(f"input latency: median {statistics.median(latencies):.1f} ms, min {min(latencies):.1f}, "
          f"max {max(latencies):.1f} ({keys} keys)")


if __name__ == "__main__":
    main()
