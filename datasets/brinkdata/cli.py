"""Command-line pieces every generator shares: output options, and writing a particle file with
its sidecar."""

import os

from .particle_io import write_particles, write_sidecar

DEFAULT_OUT_DIR = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                               "generated")


def add_output_args(parser, name, fmt="xyz"):
    parser.add_argument("--out-dir", default=DEFAULT_OUT_DIR,
                        help="folder for the particle files and their .json sidecars "
                             "(default: datasets/generated)")
    parser.add_argument("--name", default=name, help="file name prefix (default: %(default)s)")
    parser.add_argument("--format", default=fmt, choices=("xyz", "dat", "ply"),
                        help="text x y [z] per line, or binary little-endian PLY "
                             "(default: %(default)s)")


def add_sampling_args(parser, count, count_help):
    """--count, --jitter, --seed: the jittered lattice every generator starts from."""
    parser.add_argument("--count", type=int, default=count, help=count_help)
    parser.add_argument("--jitter", type=float, default=0.5, help="jitter, fraction of the spacing")
    parser.add_argument("--seed", type=int, default=0)


def add_advection_args(parser, period, period_help, dt):
    """--period, --dt: the velocity field's period and the RK4 step that carries the particles."""
    parser.add_argument("--period", type=float, default=period, help=period_help)
    parser.add_argument("--dt", type=float, default=dt, help="RK4 step (default: %(default)s)")


def output_path(args, suffix=""):
    return os.path.join(args.out_dir, "%s%s.%s" % (args.name, suffix, args.format))


def write_dataset(path, points, rho, source, comments=(), **extra):
    """Writes the particles and `<path>.json` (name, dimension, rho, count, source, command).

    `comments`: extra header comment lines, after the name, rho and source (PLY only)."""
    name = os.path.splitext(os.path.basename(path))[0]
    comments = ["brink dataset %s" % name, "rho %.17g" % rho, "source %s" % source] + list(comments)
    write_particles(path, points, comments=comments)
    write_sidecar(path, name=name, dim=int(points.shape[1]), rho=float(rho), count=len(points),
                  source=source, **extra)
    print("%s: %d particles, rho = %.6g" % (path, len(points), rho))


def float_list(text):
    return [float(x) for x in text.replace(",", " ").split()]
