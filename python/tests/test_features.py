"""brink.features(): the optional parts of this build, as `brink --version` lists them; a part left out
raises brink.InputError naming the file (or surface="poisson"), what is missing and how to get it. Each
refusal test skips in a build that has the part (its reader's own tests run then)."""
import numpy as np
import pytest

import brink
from conftest import run_cli

PARTS = ["hdf5", "npz", "open3d", "mpi"]


def without(part):
    return pytest.mark.skipif(brink.features()[part], reason=f"built with {part}")


def test_features_name_every_optional_part():
    features = brink.features()
    assert sorted(features) == sorted(PARTS)
    assert all(isinstance(built, bool) for built in features.values())
    assert "features" in brink.__all__


def test_features_agree_with_the_clis_version(cli):
    code, out, err = run_cli(cli, "--version")
    assert code == 0, err
    lines = out.splitlines()
    assert lines[:2] == ["brink " + brink.__version__, "optional parts:"]
    listed = {line.split()[0]: line.split()[1] for line in lines[2:]}
    assert listed == {part: "ON" if built else "OFF" for part, built in brink.features().items()}


@without("hdf5")
@pytest.mark.parametrize("name", ["f.hdf5", "f.h5"])
def test_hdf5_input_without_hdf5(tmp_path, name):
    (tmp_path / name).write_bytes(b"\x89HDF\r\n\x1a\n" + bytes(100))
    message = (f"{tmp_path / name}: this brink was built without HDF5 (.h5 .hdf5 input, PySPH): rebuild with "
               "libhdf5-dev installed (BRINK_WITH_HDF5=ON)")
    with pytest.raises(brink.InputError) as raised:
        brink.read(tmp_path / name)
    assert str(raised.value) == message
    (tmp_path / "frame.bin").write_bytes(b"anything")
    with pytest.raises(brink.InputError, match="frame.bin: this brink was built without HDF5"):
        brink.read(tmp_path / "frame.bin", format="hdf5")


@without("npz")
def test_npz_input_without_libzip(tmp_path):
    np.savez(tmp_path / "p.npz", x=np.arange(5.0), y=np.arange(5.0))
    with pytest.raises(brink.InputError) as raised:
        brink.read(tmp_path / "p.npz")
    assert str(raised.value) == (f"{tmp_path / 'p.npz'}: this brink was built without libzip (.npz input, numpy "
                                 "and PySPH): rebuild with libzip-dev installed (BRINK_WITH_NPZ=ON)")


@without("open3d")
def test_poisson_without_open3d():
    grid = np.stack(np.meshgrid(*[np.arange(-6.0, 7.0)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    points = grid[np.linalg.norm(grid, axis=1) <= 6]
    with pytest.raises(brink.InputError) as raised:
        brink.reconstruct_surface(points, 1.0, surface="poisson")
    assert str(raised.value) == ("surface: Screened Poisson: this brink was built without Open3D (Screened Poisson "
                                 "surfaces, --surface poisson): rebuild with libopen3d-dev installed "
                                 "(BRINK_WITH_OPEN3D=ON)")
    # The band surface, the default, needs no Open3D.
    assert brink.inspect_mesh(brink.reconstruct_surface(points, 1.0))["closed"]
