"""evaluate(), compare() and discovery."""
import numpy as np
import pytest

import brink


def test_evaluate_counts_agree_with_numpy():
    rng = np.random.default_rng(11)
    labels = rng.random(1000) < 0.3
    truth = rng.random(1000) < 0.4
    e = brink.evaluate(labels, truth)
    assert (e.tp, e.tn, e.fp, e.fn) == ((labels & truth).sum(), (~labels & ~truth).sum(),
                                        (labels & ~truth).sum(), (~labels & truth).sum())
    assert e.recall == pytest.approx(e.tp / (e.tp + e.fn))
    assert e.fpr == pytest.approx(e.fp / (e.fp + e.tn))
    assert e.mc == pytest.approx(e.recall * (1 - e.fpr))
    assert e.as_dict()["mc"] == e.mc
    # Any non-zero value is boundary, whatever its type.
    assert brink.evaluate(labels * 7.5, truth.astype(np.int32)).as_dict() == e.as_dict()


def test_evaluate_sizes_must_match():
    with pytest.raises(ValueError):
        brink.evaluate(np.zeros(5, bool), np.zeros(6, bool))


def test_compare_scores_equal_evaluating_each_method(frames):
    _, points, rho = frames["dam_break_2d"]
    names = ["hpr", "muller", "marrone"]
    scores = brink.compare(points, rho, methods=names, threads=2, parameters={"muller": {"gradient_threshold": 0.4}})
    truth = brink.exact_boundary(points, rho)
    assert [s.method for s in scores] == names
    for score in scores:
        extra = {"gradient_threshold": 0.4} if score.method == "muller" else {}
        flags = brink.detect(points, rho, method=score.method, **extra)
        assert score.as_dict() | {"seconds": 0} == {"method": score.method, "boundary_count": flags.sum(),
                                                    "seconds": 0, **brink.evaluate(flags, truth).as_dict()}


def test_compare_defaults_to_every_method(frames):
    _, points, rho = frames["vortex_2d"]
    scores = brink.compare(points, rho)
    assert [s.method for s in scores] == brink.methods()
    exact = next(s for s in scores if s.method == "exact")
    assert exact.mc == 1.0 and exact.fp == exact.fn == 0


def test_compare_refuses_parameters_of_a_method_not_compared(frames):
    _, points, rho = frames["vortex_2d"]
    assert [s.method for s in brink.compare(points, rho, methods="hpr")] == ["hpr"]  # one name, not letters
    with pytest.raises(TypeError, match="parameters of hpr must be a dict"):
        brink.compare(points, rho, methods=["hpr"], parameters={"hpr": 1.2})
    with pytest.raises(ValueError, match="muller"):
        brink.compare(points, rho, methods=["hpr"], parameters={"muller": {"gradient_threshold": 0.4}})


def test_methods_and_parameters_describe_the_registry():
    assert brink.methods() == ["hpr", "exact", "muller", "he", "orthmann", "marrone"]
    for method in brink.methods():
        table = brink.parameters(method)
        names = [row["name"] for row in table]
        assert "threads" in names and len(set(names)) == len(names)
        assert all(row["description"] for row in table)
        assert brink.method_summary(method)
    hpr = {row["name"]: row for row in brink.parameters("hpr")}
    assert hpr["gamma"]["default"] == 1.3 and hpr["gamma"]["kind"] == "number"
    assert hpr["flip"]["choices"] == ["exponential", "spherical"]
    assert hpr["rho"]["default"] is None
    assert brink.parameters("HPR") == brink.parameters("hpr")
