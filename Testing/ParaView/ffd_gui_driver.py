# SPDX-License-Identifier: BSD-3-Clause
"""Run a GUI test command and keep a screenshot of the whole X screen as it last looked.

Usage (inside xvfb-run, whose server writes its screen to a file with -fbdir):

    xvfb-run -a -s "-screen 0 1600x1000x24 -fbdir DIR" python3 ffd_gui_driver.py \\
        --framebuffer DIR/Xvfb_screen0 --screenshot out.png -- smTestDriver-pv5.11 ...

The command's exit status is returned. While it runs, the framebuffer file (XWD format) is read
ten times a second; the last reading that shows more than a blank screen is written, cropped to
what is not background, as a PNG: the ParaView window at the end of the test script, before it
closes. The screenshot is a by-product for the documentation, not part of the test's verdict.
"""

import argparse
import os
import struct
import subprocess
import sys
import time
import zlib


def parse_xwd(data):
    """(width, height, rows of RGB bytes) of a 24/32-bit TrueColor XWD image."""
    header = struct.unpack(">25I", data[:100])
    header_size, width, height = header[0], header[4], header[5]
    byte_order, bits_per_pixel, bytes_per_line = header[7], header[11], header[12]
    ncolors = header[19]
    if bits_per_pixel != 32:
        raise ValueError("only 32 bits per pixel are read, not %d" % bits_per_pixel)
    offset = header_size + 12 * ncolors
    rows = []
    for y in range(height):
        line = data[offset + y * bytes_per_line: offset + y * bytes_per_line + 4 * width]
        if byte_order == 0:  # LSBFirst: B, G, R, pad
            blue, green, red = line[0::4], line[1::4], line[2::4]
        else:
            blue, green, red = line[3::4], line[2::4], line[1::4]
        row = bytearray(3 * width)
        row[0::3], row[1::3], row[2::3] = red, green, blue
        rows.append(bytes(row))
    return width, height, rows


def crop(width, rows):
    """Rows and columns that differ from the bottom-right (background) pixel.

    The window opens at the top-left corner of a screen larger than it, so the bottom-right
    corner is the screen's background and the crop keeps the whole window.
    """
    background = rows[-1][3 * (width - 1):3 * width]
    blank = background * width
    used = [y for y, row in enumerate(rows) if row != blank]
    if not used:
        return None
    top, bottom = used[0], used[-1] + 1
    left, right = width, 0
    for row in rows[top:bottom]:
        for x in range(width):
            if row[3 * x:3 * x + 3] != background:
                left = min(left, x)
                break
        for x in range(width - 1, -1, -1):
            if row[3 * x:3 * x + 3] != background:
                right = max(right, x + 1)
                break
    return [row[3 * left:3 * right] for row in rows[top:bottom]], right - left


def write_png(path, width, rows):
    def chunk(kind, payload):
        body = kind + payload
        return struct.pack(">I", len(payload)) + body + struct.pack(">I", zlib.crc32(body))

    raw = b"".join(b"\x00" + row for row in rows)
    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", width, len(rows), 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9))
    png += chunk(b"IEND", b"")
    with open(path, "wb") as stream:
        stream.write(png)


def looks_used(data):
    """Whether a framebuffer reading shows more than one colour (a window is mapped)."""
    try:
        width, _, rows = parse_xwd(data)
    except (ValueError, struct.error):
        return False
    middle = rows[len(rows) // 2]
    return len(set(middle[i:i + 3] for i in range(0, 3 * width, 3 * 7))) > 4


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--framebuffer", help="Xvfb's screen file (-fbdir DIR/Xvfb_screen0)")
    parser.add_argument("--screenshot", help="PNG to write")
    parser.add_argument("command", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    command = args.command[1:] if args.command[:1] == ["--"] else args.command
    process = subprocess.Popen(command)
    last = None
    while process.poll() is None:
        if args.framebuffer and os.path.exists(args.framebuffer):
            with open(args.framebuffer, "rb") as stream:
                data = stream.read()
            if looks_used(data):
                last = data
        time.sleep(0.1)
    if args.screenshot and last is not None:
        width, _, rows = parse_xwd(last)
        cropped = crop(width, rows)
        if cropped:
            write_png(args.screenshot, cropped[1], cropped[0])
            print("screenshot of the GUI: %s" % args.screenshot)
    return process.returncode


if __name__ == "__main__":
    sys.exit(main())
