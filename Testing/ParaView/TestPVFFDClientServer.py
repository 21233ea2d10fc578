# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the plugin in client/server mode: the same result as the built-in session.

Usage:
    pvpython TestPVFFDClientServer.py --plugin-file <SubdivisionFFD.so> --pvserver <pvserver> \\
        [--mpiexec <mpiexec> --ranks 2]

The pipeline of TestPVFFDMPI.py (a sphere tagged with its rest coordinates and rank, bound to the
Loop surface of a box, the box edited by FFDMoveControlPoints, FFDDeform) for every binding kind
(nearest, blended and volume, each with Limit off and on), and the same edit through the one-step
FFDFreeFormDeformation (nearest and volume, Limit off and on), run first in the built-in session,
then on a pvserver on localhost (serial, or under mpiexec with --ranks ranks) with this pvpython as
its client: the plugin loaded on the server and the client, the proxies created from the client, the
results fetched to it. Each result must cover the built-in session's points and put every point
bitwise where it put the point with the same rest position (TestPVFFDMPI.compare).
"""

import os
import socket
import subprocess
import sys
import tempfile
import time

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager

from vtkmodules.vtkCommonDataModel import vtkPolyData

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ffd_pv_testing import Checker, plugin_argument_parser  # noqa: E402
import TestPVFFDMPI  # noqa: E402

SERVER_START_SECONDS = 120


def parse_arguments():
    parser = plugin_argument_parser(__doc__.splitlines()[0])
    parser.add_argument("--pvserver", required=True, help="the pvserver executable")
    parser.add_argument("--mpiexec", help="start pvserver under this mpiexec")
    parser.add_argument("--ranks", type=int, default=1, help="server ranks (with --mpiexec)")
    args, _ = parser.parse_known_args()
    return args


# Every binding kind: (FFD Bind's BindingMode, Limit). Their arrays and field data are what a
# client/server split could lose or alter.
BINDING_KINDS = (("Nearest", False), ("Blended", False), ("Volume", False),
                 ("Nearest", True), ("Blended", True), ("Volume", True))


def run_workflow():
    """Every deformation of the test pipelines, fetched to this process (detached copies): the
    three filters for each binding kind, and the one-step filter with Limit off and on."""
    results = {}
    for binding, limit in BINDING_KINDS:
        deform = TestPVFFDMPI.build_pipeline(binding, limit)
        kind = "%s%s" % (binding.lower(), ", limit" if limit else "")
        proxies = [("three filters, " + kind, deform)]
        if binding in ("Nearest", "Volume"):
            bind = deform.Input
            move = deform.Surface.Input
            # The one-step filter's scheme and level default to FFD Control Surface's, as in
            # the three-filter pipeline.
            one_step = globals()["FFDFreeFormDeformation"](
                Object=bind.Input, ControlMesh=move.Input, MovedControlMesh=move,
                Limit=int(limit), BindingMode=binding)
            proxies.append(("one-step filter, " + kind, one_step))
        for name, proxy in proxies:
            data = vtkPolyData()
            data.DeepCopy(servermanager.Fetch(proxy))
            results[name] = data
    return results


def free_port():
    with socket.socket() as probe:
        probe.bind(("localhost", 0))
        return probe.getsockname()[1]


def environment_for_mpiexec():
    """This process's environment without what MPI_Init wrote into it (pvpython runs as an MPI
    singleton): an mpiexec started with those variables takes itself for one of its ranks."""
    kept = ("OMPI_ALLOW_RUN_AS_ROOT", "OMPI_MCA_rmaps_base_oversubscribe")
    return {key: value for key, value in os.environ.items()
            if key.startswith(kept) or not key.startswith(("OMPI_", "PMIX_", "ORTE_", "OPAL_"))}


def start_server(args, port, log_path):
    """The pvserver process, once it accepts connections (None if it did not start). Its
    output goes to `log_path`: through a pipe, mpiexec's ranks hold theirs back."""
    command = [args.pvserver, "--server-port=%d" % port]
    if args.mpiexec:
        command = [args.mpiexec, "-n", str(args.ranks)] + command
    print("starting: %s" % " ".join(command), flush=True)
    with open(log_path, "w") as log:
        server = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT,
                                  env=environment_for_mpiexec())
    deadline = time.monotonic() + SERVER_START_SECONDS
    while time.monotonic() < deadline and server.poll() is None:
        with open(log_path) as log:
            if "Accepting connection" in log.read():
                return server
        time.sleep(0.2)
    server.kill()
    with open(log_path) as log:
        print("pvserver did not start:\n" + log.read())
    return None


def stop_server(server):
    """pvserver ends when its client disconnects; stop it if it does not."""
    try:
        server.wait(timeout=15)
    except subprocess.TimeoutExpired:
        server.terminate()
        try:
            server.wait(timeout=15)
        except subprocess.TimeoutExpired:
            server.kill()


def load_plugin(path, remote):
    """Load the plugin here or on the server; its proxies' functions go to this module and to
    TestPVFFDMPI, whose pipeline this test builds."""
    LoadPlugin(path, remote=remote, ns=globals())
    vars(TestPVFFDMPI).update({k: v for k, v in globals().items() if k.startswith("FFD")})


def main():
    args = parse_arguments()
    checker = Checker()
    load_plugin(args.plugin_file, remote=False)
    reference = run_workflow()
    for name, data in reference.items():
        checker.check(data.GetNumberOfPoints() > 0, "built-in session, %s: %d points"
                      % (name, data.GetNumberOfPoints()))

    port = free_port()
    log_path = os.path.join(tempfile.mkdtemp(), "pvserver.log")
    server = start_server(args, port, log_path)
    if not checker.check(server is not None, "pvserver accepts connections on port %d" % port):
        return checker.summary()
    try:
        Disconnect()
        Connect("localhost", port)
        load_plugin(args.plugin_file, remote=True)
        load_plugin(args.plugin_file, remote=False)
        remote = run_workflow()
        Disconnect()
    finally:
        stop_server(server)
        with open(log_path) as log:
            print("pvserver said:\n" + log.read())
    for name, data in remote.items():
        print("%s on the server (%d ranks):" % (name, args.ranks))
        TestPVFFDMPI.compare(checker, data, reference[name], args.ranks)
    return checker.summary()


if __name__ == "__main__":
    sys.exit(main())
