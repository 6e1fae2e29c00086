"""What the plugin adds to brink's own time, in pvbatch: the bundled bunny through Boundary Particles
and Surface from Particles against brink.detect and brink.reconstruct_surface on the same points, best
of N runs each (dim toggled between auto and 3 between runs, the same run for 3-D points, makes
ParaView run the filter again). Usage (the sandbox's pvbatch, PYTHONPATH=build/python):
pvbatch scripts/paraview/bench_plugin.py build/paraview/brink_paraview.py [THREADS] [REPEATS]"""
import os
import sys
import tempfile
import time

from paraview import simple

plugin = sys.argv[1]
threads = int(sys.argv[2]) if len(sys.argv) > 2 else 2
repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 5
simple.LoadPlugin(plugin, ns=globals())
import brink  # noqa: E402

source_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
points, _ = brink.read(os.path.join(source_dir, "data", "bunny_volume_14k.ply"))
rho = 0.30269443325815193
path = os.path.join(tempfile.mkdtemp(), "bunny.vtu")
brink.write(path, points)
reader = simple.XMLUnstructuredGridReader(FileName=[path])
reader.UpdatePipeline()


def best(run):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return min(times)


def rerun(proxy):
    def run():
        proxy.dim = "3" if proxy.dim == "auto" else "auto"
        proxy.UpdatePipeline()
    return run


flagged = BoundaryParticles(Input=reader, rho=repr(rho), threads=threads)
surface = SurfacefromParticles(Input=reader, rho=repr(rho), threads=threads)
print(f"bunny, {len(points)} particles, {threads} threads, best of {repeats}, {os.cpu_count()} cores")
print(f"Boundary Particles     {best(rerun(flagged)):.3f} s   brink.detect              "
      f"{best(lambda: brink.detect(points, rho, threads=threads)):.3f} s")
print(f"Surface from Particles {best(rerun(surface)):.3f} s   brink.reconstruct_surface "
      f"{best(lambda: brink.reconstruct_surface(points, rho, threads=threads)):.3f} s")
