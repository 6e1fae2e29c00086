"""How points get in: float64 C-contiguous arrays are read in place, everything else is converted once
to the same values, and wrong shapes are refused with a clear message."""
import re
import tracemalloc

import numpy as np
import pytest

import brink

RHO = 0.05


@pytest.fixture(scope="module")
def cloud():
    # 200K points: a copy of them (4.8 MB) stands far above anything else Python allocates in a call.
    return np.random.default_rng(7).random((200_000, 3))


def peak_python_allocation(call):
    """Peak bytes allocated through Python's and numpy's allocators (numpy reports its array buffers to
    tracemalloc) during call(); the library's own C++ buffers are not counted."""
    tracemalloc.start()
    try:
        tracemalloc.reset_peak()
        before = tracemalloc.get_traced_memory()[0]
        call()
        return tracemalloc.get_traced_memory()[1] - before
    finally:
        tracemalloc.stop()


def test_float64_c_contiguous_points_are_not_copied(cloud):
    small = dict(keep_viewpoints=False, cavity_viewpoints=False, threads=2)
    in_place = peak_python_allocation(lambda: brink.detect(cloud, RHO, **small))
    # The same measurement sees the conversion copy of a float32 array, so it can see copies.
    single = cloud.astype(np.float32)
    converted = peak_python_allocation(lambda: brink.detect(single, RHO, **small))
    assert converted >= cloud.nbytes
    assert in_place < cloud.nbytes / 20


def test_other_layouts_give_the_flags_of_their_float64_values(cloud):
    points = cloud[:20_000]
    expected = brink.detect(points, RHO)
    wide = np.zeros((len(points), 5))
    wide[:, 1:4] = points
    np.testing.assert_array_equal(brink.detect(wide[:, 1:4], RHO), expected)  # strided
    np.testing.assert_array_equal(brink.detect(np.asfortranarray(points), RHO), expected)
    np.testing.assert_array_equal(brink.detect(points.tolist(), RHO), expected)
    single = points.astype(np.float32)
    np.testing.assert_array_equal(brink.detect(single, RHO), brink.detect(single.astype(np.float64), RHO))
    reversed_rows = points[::-1]
    np.testing.assert_array_equal(brink.detect(reversed_rows, RHO), expected[::-1])


def test_input_array_is_left_unchanged(cloud):
    points = cloud[:5000].copy()
    before = points.copy()
    brink.detect(points, RHO)
    brink.exact_boundary(points, RHO)
    np.testing.assert_array_equal(points, before)


@pytest.mark.parametrize("shape", [(10, 4), (10, 1), (30,), (2, 3, 5)])
def test_wrong_shapes_are_value_errors(shape):
    # The shape is written as Python writes a tuple.
    with pytest.raises(ValueError, match=r"^points must be an \(N, 2\) or \(N, 3\) array, got shape " +
                       re.escape(str(shape)) + "$"):
        brink.detect(np.zeros(shape), RHO)


def test_non_numeric_points_are_type_errors():
    with pytest.raises(TypeError, match="points must be a numeric"):
        brink.detect(np.array([["a", "b"], ["c", "d"]]), RHO)


def test_2d_points_work_and_flag_a_square_outline():
    # A 20 x 20 lattice with rho = spacing: the 76 outline points are boundary, the inside is not.
    x, y = np.meshgrid(np.arange(20.0), np.arange(20.0))
    points = np.column_stack((x.ravel(), y.ravel()))
    flags = brink.detect(points, rho=1.0)
    outline = (points.min(axis=1) == 0) | (points.max(axis=1) == 19)
    np.testing.assert_array_equal(flags, outline)
