# SPDX-FileCopyrightText: Copyright (c) the RBFKNN developers
# SPDX-License-Identifier: BSD-3-Clause
"""The plugin's filters in a parallel pvbatch, or on a pvserver cluster that pvpython
connects to, give the serial answer.

  mpirun -np N pvbatch --mpi TestRBFKNNPluginMPI.py --plugin RBFKNN.so --data Data/scan.vtp
  pvpython TestRBFKNNPluginMPI.py --plugin RBFKNN.so --data Data/scan.vtp \
      --pvserver mpiexec pvserver

The script (on the first rank, or the client; the other ranks serve the pipeline)
reads the sample, spreads its points over the ranks with ParaView's Distribute Points
filter, smooths (4 iterations) and decimates (50^3) them with the plugin's proxies,
fetches both results, and compares them, sorted, with the wrapped classes run
serially on the whole file (controller None), to 1e-12. With --pvserver it first
starts `mpiexec -n 2 pvserver` on a free port of the loopback address, connects to
it, loads the plugin on the server and the client, and stops the server on every
exit path (a time limit of 240 s on the whole).
"""
import argparse
import os
import signal
import socket
import subprocess
import sys
import time

from paraview import servermanager
from paraview.simple import Connect, Disconnect, DistributePoints, LoadPlugin, XMLPolyDataReader
import paraview.simple

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from rbfknn import vtkGridDecimatePoints, vtkRBFKNNSmoothFilter
from rbfknn_compare import max_difference, sorted_points


def start_server(mpiexec, pvserver, ranks=2, seconds=120):
    """`mpiexec -n ranks pvserver` on a free loopback port, once it accepts
    connections: (process, port)."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    # pvpython is an MPI singleton: its OMPI_/PMIX_ variables would make mpiexec think
    # it runs inside that job.
    env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_", "PRTE_"))}
    env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    server = subprocess.Popen(
        [mpiexec, "-n", str(ranks), "--oversubscribe", pvserver, f"--server-port={port}",
         "--hostname=127.0.0.1", "--timeout=4"], env=env, start_new_session=True)
    deadline = time.monotonic() + seconds
    while not listening(port):
        if server.poll() is not None or time.monotonic() > deadline:
            stop_server(server)
            raise RuntimeError(f"pvserver did not listen on port {port} within {seconds} s")
        time.sleep(0.2)
    return server, port


def listening(port):
    """Is a socket listening on `port`? (Read from /proc, so that no probe takes the
    one connection pvserver accepts.)"""
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        try:
            with open(table, encoding="ascii") as handle:
                for line in handle.readlines()[1:]:
                    fields = line.split()
                    if fields[3] == "0A" and int(fields[1].rsplit(":", 1)[1], 16) == port:
                        return True
        except OSError:
            pass
    return False


def stop_server(server):
    """End the server's whole process group (mpiexec and its ranks)."""
    for sig, wait in ((signal.SIGTERM, 10), (signal.SIGKILL, 10)):
        if server.poll() is not None:
            return
        try:
            os.killpg(server.pid, sig)
        except ProcessLookupError:
            return
        try:
            server.wait(wait)
        except subprocess.TimeoutExpired:
            pass


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--pvserver", nargs=2, metavar=("MPIEXEC", "PVSERVER"))
    args, _ = parser.parse_known_args()
    if not args.pvserver:
        return check(args)
    signal.signal(signal.SIGALRM, lambda *a: sys.exit("time limit of 240 s reached"))
    signal.alarm(240)
    server, port = start_server(*args.pvserver)
    try:
        Connect("127.0.0.1", port)
        LoadPlugin(args.plugin, remote=True)
        failures = check(args)
        Disconnect()
        return failures
    finally:
        stop_server(server)


def check(args):
    LoadPlugin(args.plugin, remote=False)
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()

    reader = XMLPolyDataReader(FileName=[args.data])
    spread = DistributePoints(Input=reader)
    smooth = paraview.simple.RBFKNNSmooth(Input=spread, NumberOfIterations=4)
    decimate = paraview.simple.GridDecimatePoints(Input=smooth, GridResolution=[50, 50, 50])
    decimate.UpdatePipeline()
    pieces = [spread.GetDataInformation().DataInformation.GetNumberOfPoints()]
    got_smooth = sorted_points(servermanager.Fetch(smooth))
    got_decimate = sorted_points(servermanager.Fetch(decimate))

    r = vtkXMLPolyDataReader()
    r.SetFileName(args.data)
    s = vtkRBFKNNSmoothFilter()
    s.SetController(None)
    s.SetNumberOfIterations(4)
    s.SetInputConnection(r.GetOutputPort())
    d = vtkGridDecimatePoints()
    d.SetController(None)
    d.SetGridResolution(50, 50, 50)
    d.SetInputConnection(s.GetOutputPort())
    d.Update()
    failures = 0
    for name, got, expected in (("smoothing", got_smooth, sorted_points(s.GetOutput())),
                                ("decimation", got_decimate, sorted_points(d.GetOutput()))):
        diff = max_difference(got, expected)
        ok = diff <= 1e-12
        failures += 0 if ok else 1
        print(f"{ranks} rank(s), plugin {name}: {len(got)} points (serial {len(expected)}), "
              f"max difference {diff:.3g}: {'ok' if ok else 'FAILED'}", flush=True)
    print(f"{pieces[0]} points distributed over {ranks} rank(s)", flush=True)
    return failures


if __name__ == "__main__":
    if main():
        sys.exit(1)  # on success, end normally: sys.exit skips pvbatch's MPI finalize
