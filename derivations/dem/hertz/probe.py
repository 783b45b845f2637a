"""The packing's elastic moduli by LAMMPS's own strain-controlled probe (protocol step 6 of the package's docstring).

``probe_moduli`` runs each strain of ``STRAINS``, + and -, from the restart
``make_packing`` wrote, each in its own LAMMPS session (``workers`` at a time),
and reads K, G and the columns of the 6 x 6 stiffness C from the stress
changes; ``isotropic_projection`` gives kappa and G of C.

>>> [round(v, 12) for v in isotropic_projection(np.eye(6))]
[0.333333333333, 0.8]
"""
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from ..runs import lammps_session
from . import session
from .settings import STRAINS, VOIGT, hertz_settings

__all__ = ["isotropic_projection", "probe_moduli"]


def _progress(total, desc):
    """A tqdm bar on a terminal, else a stand-in that does nothing."""
    if sys.stderr.isatty():
        from tqdm import tqdm

        return tqdm(total=total, desc=desc, leave=False)

    class Quiet:
        def update(self, n=1):
            pass

        def set_postfix_str(self, text):
            pass

        def close(self):
            pass

    return Quiet()


def _probe_run(task):
    """One strain of the probe (protocol step 6) from the restart; the stress before and after, and the checks."""
    restart, s, name, sign, round_trip = task
    start = time.perf_counter()
    eps = sign * s["strain"]
    lmp = lammps_session()
    try:
        session.begin(lmp, s, restart, friction=True, restart=True)
        before = session.read_state(lmp, s)
        old = set(map(tuple, before["pairs"].tolist()))
        checks = {"max_ft_over_mu_fn": 0.0, "slipping": 0, "opened": 0, "closed": 0}

        def watch(state):
            ratio = state["ft"] / (s["mu"] * state["fn"])
            new = set(map(tuple, state["pairs"].tolist()))
            checks["max_ft_over_mu_fn"] = max(checks["max_ft_over_mu_fn"], float(ratio.max()))
            checks["slipping"] = max(checks["slipping"], int((ratio >= 1 - 1e-9).sum()))
            checks["opened"] = max(checks["opened"], len(old - new))
            checks["closed"] = max(checks["closed"], len(new - old))

        watch(before)
        at_rest_before = session.at_rest(before, s)
        session.impose_strain(lmp, s, name, eps, before)
        steps, after = session.relax(lmp, s, f"the probe's strain {name} {'+' if sign > 0 else '-'}{s['strain']!r}",
                              watch=watch)
        trip = None
        if round_trip:
            folder = Path(tempfile.mkdtemp(prefix="hertz-trip-"))
            lmp.command(f"write_restart {folder / 'strained.restart'}")
    finally:
        lmp.close()
    if round_trip:
        trip = session.round_trip(folder / "strained.restart", s, after)
        (folder / "strained.restart").unlink(missing_ok=True)
        folder.rmdir()
    opened, closed = session.same_contacts(before, after)
    return {"strain": name, "sign": sign, "eps": eps, "sigma_before": before["sigma"].tolist(),
            "sigma_after": after["sigma"].tolist(), "pressure_before": before["pressure"],
            "pressure_after": after["pressure"], "volume_before": before["box"]["volume"],
            "volume_after": after["box"]["volume"], "box_after": after["box"], "relax_steps": steps,
            "at_rest_before": bool(at_rest_before), "contacts_before": int(len(before["fn"])),
            "contacts_after": int(len(after["fn"])), "opened": opened, "closed": closed,
            "max_opened_or_closed_during": max(checks["opened"], checks["closed"]),
            "max_ft_over_mu_fn": checks["max_ft_over_mu_fn"], "slipping": checks["slipping"],
            "max_ft_over_mu_fn_after": float((after["ft"] / (s["mu"] * after["fn"])).max()),
            "max_net_force_after": after["max_net_force"], "mean_contact_force_after": after["mean_force"],
            "stress_from_contacts_relative_difference": max(before["stress_check"], after["stress_check"]),
            "round_trip": trip, "seconds": time.perf_counter() - start}


def isotropic_projection(C):
    """(kappa, G): the bulk and shear moduli of the isotropic projection of a 6 x 6 Voigt stiffness (engineering shear).

    kappa = (C11 + C22 + C33 + 2 (C12 + C13 + C23)) / 9, G = (C11 + C22 + C33 - (C12 + C13 + C23) + 3 (C44 + C55 + C66)) / 15:
    ``packing_moduli.report.isotropic_projection``, by which the command's tensors are read, without its nu.

    >>> lam, G = 2.0, 1.0
    >>> C = np.zeros((6, 6)); C[:3, :3] = lam; C[range(3), range(3)] += 2 * G; C[range(3, 6), range(3, 6)] = G
    >>> [round(v, 12) for v in isotropic_projection(C)]  # kappa = lambda + 2 G / 3
    [2.666666666667, 1.0]
    """
    from ...packing_moduli.report import isotropic_projection as projection

    kappa, G, _ = projection(C)  # the one the command's tensors are read with
    return kappa, G


def probe_moduli(restart, settings=None, /, *, strains=tuple(STRAINS)):
    """The moduli of the packing in ``restart`` (``make_packing``'s), by LAMMPS's strain-controlled probe (step 6).

    ``strains``: which of ``STRAINS`` to run, each + and -. Returns K (from
    ``iso``), G (from ``xy``), each measured column of C (Voigt, Pa), the
    isotropic projection when all six columns are there, every run's record
    and the checks (contacts opened or closed, slip). Runs ``workers`` at a
    time in their own processes. Skipped as a doctest (about 1 s a run for 150
    spheres, a minute for 3000):

    >>> from derivations.dem.hertz import make_packing
    >>> packing = make_packing({"n": 150})  # doctest: +SKIP
    >>> probe = probe_moduli(packing["restart"], {"n": 150}, strains=("iso", "xy"))  # doctest: +SKIP
    >>> probe["K"] > 0 and probe["G"] > 0  # doctest: +SKIP
    True
    """
    s = hertz_settings(settings)
    unknown = [name for name in strains if name not in STRAINS]
    if unknown or not strains:
        raise ValueError(f"strains = {strains!r}: each must be one of {', '.join(STRAINS)}")
    restart = Path(restart)
    if not restart.is_file():
        raise FileNotFoundError(f"{restart} is missing: make it with make_packing")
    tasks = [(str(restart), s, name, sign, k == 0) for k, (name, sign) in
             enumerate((name, sign) for name in strains for sign in (1, -1))]
    bar = _progress(len(tasks), "probe")
    runs = []
    start = time.perf_counter()
    if s["workers"] == 1:
        for task in tasks:
            runs.append(_probe_run(task))
            bar.update()
    else:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor, as_completed

        with ProcessPoolExecutor(max_workers=min(s["workers"], len(tasks)),
                                 mp_context=multiprocessing.get_context("spawn")) as pool:
            futures = [pool.submit(_probe_run, task) for task in tasks]
            for future in as_completed(futures):
                bar.update()
            runs = [future.result() for future in futures]
    bar.close()
    by = {(run["strain"], run["sign"]): run for run in runs}
    out = {"strain": s["strain"], "runs": runs, "seconds": time.perf_counter() - start, "columns": {}}
    for name in strains:
        plus, minus = by[name, 1], by[name, -1]
        if name == "iso":
            ev_plus = plus["volume_after"] / plus["volume_before"] - 1
            ev_minus = minus["volume_after"] / minus["volume_before"] - 1
            out["K"] = -(plus["pressure_after"] - minus["pressure_after"]) / (ev_plus - ev_minus)
            out["iso_volumetric_strains"] = [ev_plus, ev_minus]
            out["iso_stress_change"] = ((np.array(plus["sigma_after"]) - np.array(minus["sigma_after"]))
                                        / (ev_plus - ev_minus)).tolist()
        else:
            out["columns"][name] = ((np.array(plus["sigma_after"]) - np.array(minus["sigma_after"]))
                                    / (plus["eps"] - minus["eps"])).tolist()
    if "xy" in out["columns"]:
        out["G"] = out["columns"]["xy"][5]
    if all(name in out["columns"] for name in VOIGT):
        C = np.column_stack([out["columns"][name] for name in VOIGT])
        out["C"] = C.tolist()
        out["kappa_iso"], out["G_iso"] = isotropic_projection(C)
        out["asymmetry"] = float(np.abs(C - C.T).max() / np.abs(C).max())
    out["checks"] = {
        "opened": sum(run["opened"] for run in runs), "closed": sum(run["closed"] for run in runs),
        "max_opened_or_closed_during": max(run["max_opened_or_closed_during"] for run in runs),
        "max_ft_over_mu_fn": max(run["max_ft_over_mu_fn"] for run in runs),
        "slipping": max(run["slipping"] for run in runs),
        "all_at_rest_before": all(run["at_rest_before"] for run in runs),
        "stress_from_contacts_relative_difference": max(run["stress_from_contacts_relative_difference"] for run in runs),
    }
    out["round_trip"] = next(run["round_trip"] for run in runs if run["round_trip"] is not None)
    return out
