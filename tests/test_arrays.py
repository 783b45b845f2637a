"""The paper's arrays (Figs. 3 and 5): rotation at edges and corners, the zeta fits, and every cached sweep recomputed."""
import json
import tempfile
from pathlib import Path

import numpy as np
import pytest

from derivations import arrays, lattice, response, solve


def test_prohibiting_the_corner_rotations_of_the_lone_fcc_cell_removes_the_effect():
    atoms = lattice.cell("fcc")
    corners = [s for s, g in enumerate(lattice.grid_coordinates(atoms).tolist()) if set(g) <= {0, 2}]
    nu = solve.uniaxial_problem(atoms, axis="x", rotation=corners).solve(1.0).poisson_ratio()
    assert abs(nu - 0.0) < 1e-10  # Eq. (4) at alpha = 1


@pytest.mark.parametrize("kind, n", [("fcc", 3), ("bcc", 3)])
def test_rotation_starts_at_the_edges_and_corners(kind, n):
    """Only corner and edge spheres feel a moment under the affine strain; prohibit theirs alone and zeta = 1."""
    atoms = lattice.array(kind, n)
    M, planes = arrays.affine_moments(atoms), arrays.boundary_planes(atoms)
    driven = np.where(M > 1e-12)[0]
    assert set(planes[driven]) == {2, 3} and np.all(M[planes <= 1] < 1e-12)
    for alpha in (0.5, 1.5):
        nu = solve.uniaxial_problem(atoms, axis="x", rotation=driven).solve(alpha).poisson_ratio()
        assert abs(response.zeta_eq4star(nu, alpha, kind) - 1) < 1e-10
        nu_free = solve.uniaxial_problem(atoms, axis="x", rotation="free").solve(alpha).poisson_ratio()
        assert response.zeta_eq4star(nu_free, alpha, kind) < 0.99


SWEEPS = [(kind, n, rotation) for kind, sizes in arrays.ARRAYS.items() for n in sizes for rotation in arrays.ROTATIONS]


@pytest.mark.parametrize("kind, n, rotation", SWEEPS)
def test_every_cached_sweep_is_what_the_solver_gives_now(kind, n, rotation):
    """All 32 cached sweeps recomputed: a cached value off by 1e-12 fails (the whole set takes about 20 s)."""
    alphas, nu = arrays.cached(kind, n, rotation)
    assert tuple(alphas) == arrays.ALPHAS
    np.testing.assert_allclose(nu, arrays.sweep(kind, n, rotation), rtol=0, atol=1e-12)


def test_cache_holds_exactly_the_listed_sweeps_and_names_its_rebuild():
    entries = json.loads(arrays.CACHE_FILE.read_text())["sweeps"]
    assert sorted(entries) == sorted(arrays.key(*s) for s in SWEEPS)
    with pytest.raises(ValueError, match="n = 11 is not one of 1, 2, 3, 4, 5, 6, 7, 8"):  # not a cached size
        arrays.cached("fcc", 11, "free")


@pytest.mark.parametrize("kind, n", [("fcc", 2), ("bcc", 27)])
def test_zeta_is_fitted_over_alpha_in_0_2(kind, n):
    """The fit range of Figs. 3 and 5 is the 20 cached alphas in (0, 2]; a fit over (0, 1] would differ visibly."""
    alphas, nu = arrays.cached(kind, n, "free")
    inside = (alphas > 0) & (alphas <= 2)
    assert inside.sum() == 20
    assert arrays.fitted_zeta(kind, n) == response.fit_zeta(nu[inside], alphas[inside], kind)
    half = (alphas > 0) & (alphas <= 1)
    assert abs(response.fit_zeta(nu[half], alphas[half], kind) - arrays.fitted_zeta(kind, n)) > 1e-4


# ---------------------------------------------------------------- bad input (issue 13)

#: A folder that does not exist (in a fresh temporary folder: no other run can have created it).
MISSING = Path(tempfile.mkdtemp()) / "missing"


@pytest.mark.parametrize("call, named", [
    (lambda: arrays.cached("hcp", 1, "free"), "kind = 'hcp'"), (lambda: arrays.cached("sc", 1, "free"), "kind = 'sc'"),
    (lambda: arrays.cached("fcc", 1, "none"), "rotation = 'none'"), (lambda: arrays.cached("fcc", 9, "free"), "n = 9"),
    (lambda: arrays.fitted_zeta("sc", 1), "kind = 'sc'"),
    (lambda: arrays.pointwise_zeta("fcc", 3, rotation="x"), "rotation = 'x'"),
    (lambda: arrays.fitted_zeta("fcc", 2, alpha_max=0), "alpha_max = 0"),
    (lambda: arrays.fitted_zeta("fcc", 2, alpha_max=-1), "alpha_max = -1"),
    (lambda: arrays.fitted_zeta("fcc", 2, alpha_max=float("nan")), "alpha_max = nan"),
    (lambda: arrays.fitted_zeta("fcc", 2, alpha_max=0.05), "alpha_max = 0.05"),
    (lambda: arrays.smallest_array_with_zeta("bcc", float("nan")), "threshold = nan"),
    (lambda: arrays.smallest_array_with_zeta("bcc", "0.9"), "threshold = '0.9'"),
    (lambda: arrays.key("fcc", 1, "free", alphas=[]), "alphas = \\[\\]"),
    (lambda: arrays.key("fcc", 1, "free", alphas=[float("nan")]), "alpha = nan"),
    (lambda: arrays.boundary_planes(lattice.unit_cell("fcc")), "periodic"),
    (lambda: arrays.boundary_planes("x"), "got a str"),
    (lambda: arrays.rebuild_cache(path=MISSING / "a.json"), "missing' does not exist"),
])
def test_bad_arguments_are_refused_by_name(call, named):
    with pytest.raises(ValueError, match=named):
        call()


def test_valid_edges_are_accepted():
    assert arrays.cached("fcc", 2.0, "free")[1].shape == (21,)  # a whole float n
    assert arrays.fitted_zeta("fcc", 2, alpha_max=0.1) > 0  # the smallest cached alpha alone
    assert arrays.smallest_array_with_zeta("bcc", 2.0) is None


def test_a_cached_nu_outside_the_poisson_range_is_named(tmp_path):
    data = json.loads(arrays.CACHE_FILE.read_text())
    first = next(iter(data["sweeps"].values()))
    first["nu"][3] = 5.0
    path = tmp_path / "arrays.json"
    path.write_text(json.dumps(data))
    with pytest.raises(ValueError, match="is 5.0, not a Poisson's ratio"):
        arrays.read_cache(path=path)
