# SPDX-License-Identifier: BSD-3-Clause
"""Pieces the pvpython and pvbatch tests of the SubdivisionFFD plugin share.

builtins.max and math.fsum, not max and sum: a ProgrammableSource running in the same
interpreter imports VTK's numpy algorithms (their own sum, max, ...) into __main__.
"""

import argparse
import builtins
import math


def plugin_argument_parser(description):
    """An argument parser with the --plugin-file option every test takes; add others to it.

    Parse with parse_known_args: pvpython may leave its own options in argv.
    """
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--plugin-file", required=True, help="path to SubdivisionFFD.so")
    return parser


class Checker:
    """Collects failures so that one run reports every broken check."""

    def __init__(self):
        self.failures = []

    def check(self, condition, message):
        print("%s %s" % ("ok  " if condition else "FAIL", message))
        if not condition:
            self.failures.append(message)
        return condition

    def summary(self):
        """Print the failed checks (or that all passed); the exit status: 1 if any failed."""
        if self.failures:
            print("\n%d check(s) failed:" % len(self.failures))
            for message in self.failures:
                print("  " + message)
            return 1
        print("\nall checks passed")
        return 0


def get_points(data):
    """The points of a fetched data set, as a list of (x, y, z)."""
    return [data.GetPoint(i) for i in range(data.GetNumberOfPoints())]


def distance(a, b):
    return math.sqrt(math.fsum((a[k] - b[k]) ** 2 for k in range(3)))


def max_distance(points_a, points_b):
    """Largest distance between corresponding points of two lists of points."""
    return builtins.max((distance(a, b) for a, b in zip(points_a, points_b)), default=0.0)


def diagonal(data):
    """The diagonal of a data set's bounding box."""
    b = data.GetBounds()
    return math.sqrt(math.fsum((b[2 * i + 1] - b[2 * i]) ** 2 for i in range(3)))
