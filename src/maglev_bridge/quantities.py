"""Every result key, declared once: unit, sign convention, meaning, label and display scale.

A key of a result file (``results/metrics/*.json``, the study and paper tables) is a row of
``QUANTITIES``. A row's key may be a template whose fields name the configuration it is made
for: ``{line}`` a loaded line of ``LINES``, ``{cutoff}`` a low-pass cut-off [Hz] of config
``metrics.lowpass``, ``{acc_band}`` / ``{force_band}`` a band of ``metrics.acc_bands`` /
``force_bands``; so ``bridge_acc50_max`` is the row ``{line}_acc{cutoff}_max`` and
``metrics.lowpass`` may hold any cut-offs. ``RUN`` are the rows of one run's metrics, in
their file's order (``analysis.metrics.run_metrics`` refuses a key it does not declare),
``STUDY_COLUMNS`` the run rows every study table carries. ``results/README.md``, the metrics
of ``maglev-bridge run``, the study tables, figure labels and the paper's tables read them:
a new metric is its function in ``analysis.metrics`` plus one row here. It imports nothing
(but ``re`` and ``dataclasses``), so every floor may read it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace


@dataclass(frozen=True)
class Quantity:
    """One result key: SI ``unit`` ("-" dimensionless, "row unit" a reported row's),
    ``meaning`` (a line of results/README.md), ``sign`` convention where one applies, a short
    ``label`` for axes and table headers, and ``shown``: (scale, unit) of the figures and
    the paper's tables where they differ from SI (``1e3, "mm"``)."""

    unit: str
    meaning: str
    label: str = ""
    shown: tuple[float, str] | None = None
    sign: str = ""


Q = Quantity
MM = (1e3, "mm")
DOWN, ATTRACTION, MAGNITUDE = "downward +", "attraction on the train +", "|value|"
LINES = {"bridge": "bridge", "rail": "F-rail"}  # loaded lines: key prefix -> words
FIELDS = {  # template field -> what it matches in a key
    "line": "|".join(LINES),
    "cutoff": r"\d+(?:\.\d+)?",
    "acc_band": "[a-z][a-z0-9]*",
    "force_band": "[a-z][a-z0-9]*",
}

RUN: dict[str, Quantity] = {
    # identity of a run
    "case": Q("-", "case name (<model>_<speed_kmh>[_<variant>])"),
    "model": Q("-", "model (an entry of config models) or a study/identified variant"),
    "speed": Q("m/s", "train speed", "speed"),
    "dt": Q("s", "time step of the stored history", "time step"),
    # per loaded line: the structure's output point (mid-span of the paper's bridge)
    "{line}_defl_max": Q(
        "m",
        "max {line} deflection at the output point over the passage",
        "{line} deflection",
        MM,
        DOWN,
    ),
    "{line}_acc{cutoff}_max": Q(
        "m/s^2",
        "max absolute {line} acceleration after the "
        "{cutoff} Hz zero-phase 4th-order Butterworth low-pass",
        "{line} acc., {cutoff} Hz",
        sign=MAGNITUDE,
    ),
    "{line}_acc_{acc_band}_freq": Q(
        "Hz",
        "{line} acceleration spectrum (unfiltered): peak frequency in the {acc_band} band{range}",
        "{line} acc. {acc_band}-band peak",
    ),
    "{line}_acc_{acc_band}_amp": Q(
        "m/s^2",
        "{line} acceleration spectrum: peak amplitude in the {acc_band} band{range}",
        "{line} acc. {acc_band}-band amplitude",
    ),
    "{line}_acc_{acc_band}_prominence": Q(
        "-", "that peak over the median of its neighbouring bands"
    ),
    "{line}_acc_end_share": Q(
        "-",
        "{line} acceleration: largest |value| over the record's "
        "last period of its lowest-band peak, over its largest |value| "
        "(0: the record ends at rest, as the spectra assume)",
    ),
    "rail_local_defl_max": Q(
        "m",
        "max F-rail minus bridge deflection at the output point",
        "F-rail local deflection",
        MM,
        DOWN,
    ),
    "rail_local_share": Q("-", "rail_local_defl_max / rail_defl_max", "local deflection share"),
    # suspension force and gap: force point 0, the rear magnet pair of the leading module (the
    # paper does not say which point its Figs. 11, 12 and 16 show), unless *_front or *_all; for
    # a sprung or passive vehicle the leading contact, its gap the contact spring's stretch
    "force_std": Q(
        "N",
        "standard deviation of the force of point 0 (leading module, rear pair; else the leading "
        "contact)",
        "force std",
        sign=ATTRACTION,
    ),
    "gap_std": Q(
        "m",
        "standard deviation of the gap of point 0 (leading module, rear pair; else the leading "
        "contact's spring stretch)",
        "gap std",
        MM,
    ),
    "force_range": Q("N", "max - min of the force of point 0", "force range"),
    "gap_range": Q("m", "max - min of the gap of point 0", "gap range", MM),
    "force_std_front": Q(
        "N",
        "standard deviation of the force of the leading module's front pair",
        "force std, front",
    ),
    "gap_std_front": Q(
        "m",
        "standard deviation of the gap of the leading module's front pair",
        "gap std, front",
        MM,
    ),
    "force_range_front": Q("N", "max - min of the force of the leading module's front pair"),
    "gap_range_front": Q("m", "max - min of the gap of the leading module's front pair", shown=MM),
    "force_std_all": Q("N", "standard deviation of the force over every point"),
    "gap_std_all": Q("m", "standard deviation of the gap over every point", shown=MM),
    "force_mean": Q("N", "mean force over every point and step", sign=ATTRACTION),
    "gap_mean": Q("m", "mean gap over every point and step", shown=MM),
    "force_rated": Q("N", "static (rated) force per point", sign=ATTRACTION),
    "gap_rated": Q("m", "rated gap c0 (0 for a spring contact)", shown=MM),
    "force_{force_band}_freq": Q(
        "Hz",
        "force spectrum (deviation from rated): peak frequency in the {force_band} band{range}",
        "force {force_band}-band peak",
    ),
    "force_{force_band}_amp": Q(
        "N",
        "force spectrum: peak amplitude in the {force_band} band{range}",
        "force {force_band}-band amplitude",
    ),
    "force_{force_band}_prominence": Q("-", "that peak over the median of its neighbouring bands"),
    "force_end_share": Q(
        "-",
        "force of point 0: largest deviation from the rated force over "
        "the record's last period of its lowest-band peak, over its largest "
        "deviation",
    ),
    "end_share_warnings": Q(
        "-",
        "the *_end_share keys above config metrics.ringing_limit: "
        "spectra of a record cut while ringing (their amplitudes hold for "
        "this record length only)",
    ),
}

# the run rows of every study table (``analysis.studies.metric_rows``), NaN where a run lacks one
STUDY_COLUMNS = (
    "bridge_defl_max",
    "{line}_acc{cutoff}_max",
    "rail_local_defl_max",
    "force_std",
    "gap_std",
    "force_local_amp",
    "bridge_acc_local_amp",
)

OTHER: dict[str, Quantity] = {
    "speed_kmh": Q("km/h", "train speed", "speed", sign=""),
    "vehicle": Q("-", "vehicle entry (config vehicles) of a sweep's run"),
    "seed": Q("-", "random-profile seed (empty: smooth guideway)"),
    "irregularity_seed": Q(
        "-", "random-profile seed of a convergence trial (empty: smooth guideway)"
    ),
    "grid_step": Q(
        "m", "table step of the magnet-averaged irregularity profile (empty: smooth guideway)"
    ),
    "variant": Q("-", "model variant of a track-parameter row"),
    "n_spans": Q("-", "girders in sequence of the model's structure"),
    "span_m": Q("m", "length of the structure's first girder"),
    "rail_ends": Q(
        "-", "the F-rail's ends (config track.rail_ends: free or continuous; empty without F-rail)"
    ),
    "static_defl": Q(
        "m", "static deflection at the output point under the uniform train load (FE)"
    ),
    "daf": Q("-", "dynamic amplification: bridge_defl_max / static_defl"),
    "f1_A": Q("Hz", "fundamental frequency of model A"),
    "f1_B": Q("Hz", "fundamental frequency of model B"),
    "elements_A": Q("-", "elements of FE model A (beams + springs)"),
    "elements_B": Q("-", "elements of FE model B"),
    "first_local": Q("Hz", "lowest local F-rail mode below band_below"),
    "local_band": Q("Hz", "[lowest, highest] local mode below band_below"),
    "n_local_below": Q("-", "number of local modes below band_below"),
    "band_below": Q("Hz", "upper limit of the local-mode statistics (Fig. 6: 100 Hz)"),
    "global_in_55_75": Q("Hz", "frequencies of global modes inside 55-75 Hz (empty: none)"),
    "local": Q(
        "-", "per target wavelength [m]: freq [Hz] and wavelength [m] of the nearest local mode"
    ),
    "cutoff": Q("Hz", "low-pass applied to the single-mode histories"),
    "wavelengths": Q("-", "per target wavelength [m]: the quantities below"),
    "modes": Q("-", "indices of the local mode pair in the modal basis"),
    "freq": Q("Hz", "frequencies of the local mode pair"),
    "wavelength": Q("m", "wavelength of the local mode"),
    "excitation_freq_nominal": Q("Hz", "v / target wavelength (eq. 10)"),
    "excitation_freq": Q("Hz", "v / mode wavelength (eq. 10)"),
    "rail_acc_peak_freq": Q("Hz", "peak of the mode pair's F-rail acceleration spectrum"),
    "rail_acc_peak_amp": Q("m/s^2", "its amplitude"),
    "rail_acc_max_entering": Q(
        "m/s^2", "max absolute F-rail acceleration of the pair while the train enters"
    ),
    "rail_acc_max_covering": Q("m/s^2", "... while it covers the span"),
    "rail_acc_max_leaving": Q("m/s^2", "... while it leaves"),
    "load_max_entering": Q(
        "N/kg^0.5", "max absolute generalised load of the mode while the train enters"
    ),
    "load_max_covering": Q("N/kg^0.5", "... while it covers the span"),
    "load_max_leaving": Q("N/kg^0.5", "... while it leaves"),
    "k_support": Q("N/m", "fastener stiffness per rail bed per track"),
    "bed_longitudinal_stiffness": Q(
        "N/m", "longitudinal spring per rail bed per track at the rail axis"
    ),
    "physical": Q("-", "the stiffness lies in the study's physical range"),
    "f1": Q("Hz", "first natural frequency of the variant"),
    "f1_reference": Q("Hz", "first natural frequency of the reference model"),
    "f1_diff": Q("Hz", "f1 minus f1_reference"),
    "axial_min_hz": Q("Hz", "lowest axial mode (empty with uz-only beds)"),
    "bridge_defl_max_rel": Q("-", "bridge_defl_max relative to uz-only beds, minus 1"),
    "bridge_acc80_max_rel": Q("-", "bridge_acc80_max relative to uz-only beds, minus 1"),
    "rail_acc80_max_rel": Q("-", "rail_acc80_max relative to uz-only beds, minus 1"),
    "force_std_rel": Q("-", "force_std relative to uz-only beds, minus 1"),
    "support_spacing": Q("m", "rail-bed spacing"),
    "local_min_hz": Q("Hz", "lowest local mode below 100 Hz"),
    "local_median_hz": Q("Hz", "median local mode below 100 Hz"),
    "n_local_below_100": Q("-", "number of local modes below 100 Hz"),
    "set": Q("-", "parameter set (default or identified)"),
    "f_max": Q("Hz", "modal cut-off"),
    "n_modes": Q("-", "modes kept"),
    "pseudo_modes": Q(
        "-", "pseudo-modes kept as modal co-ordinates after the modes (modal.truncation: augmented)"
    ),
    "study": Q("-", "what the convergence row varies: dt, shape_step or cut-off"),
    "truncation": Q(
        "-",
        "modes above the cut-off: none, static (residual flexibility) or "
        "augmented (and pseudo-modes; config modal.truncation)",
    ),
    "shape_step": Q(
        "m", "tabulation step of the magnet-seen shapes (config simulation.shape_step)"
    ),
    "id": Q("-", "row id of paper/reported.yaml"),
    "quantity": Q("-", "what the paper reports"),
    "where": Q("-", "where in the paper"),
    "unit": Q("-", "unit of paper / reproduced"),
    "paper": Q("row unit", "the paper's value"),
    "reproduced": Q("row unit", "ours on the default set"),
    "default": Q("row unit", "ours on the default set"),
    "rel_error": Q("-", "(reproduced - paper) / paper"),
    "rel_error_default": Q("-", "(default - paper) / paper"),
    "tolerance": Q("-", "the tolerance the row is judged with"),
    "tolerance_rel": Q("-", "relative tolerance of the row"),
    "status": Q("-", "match / differs on the default set"),
    "identified": Q("row unit", "ours on the identified set"),
    "rel_error_identified": Q("-", "(identified - paper) / paper"),
    "status_identified": Q("-", "match / differs on the identified set"),
    "p05": Q("row unit", "5 % quantile over the UQ samples"),
    "p50": Q("row unit", "median over the UQ samples"),
    "p95": Q("row unit", "95 % quantile over the UQ samples"),
    "inside": Q("-", "the paper's value lies in [p05, p95]"),
    "holds_share": Q("-", "share of UQ samples in which an ordering or presence row holds"),
    "n_runs": Q("-", "stable UQ samples behind the band"),
    "band_flag": Q(
        "-",
        "where the default set's status and the band disagree: a match with the "
        "paper outside the band, or the reverse",
    ),
    "band_flag_identified": Q("-", "the same for the identified set's status"),
    "sample": Q("-", "sample index"),
    "load_model": Q("-", "point or spread (electromagnet.load_model)"),
    "fastener_damping": Q("N s/m", "rail-pad dashpot per rail bed per track"),
    "zeta": Q("-", "Rayleigh damping ratio at both anchors"),
    "f_anchor": Q("Hz", "upper Rayleigh anchor frequency"),
    "magnet_length": Q("m", "magnet length l_s"),
    "observer_omega": Q("rad/s", "observer bandwidth"),
    "girder_timoshenko": Q(
        "-", "share of the girders' shear flexibility and rotary inertia (0 = Euler-Bernoulli)"
    ),
    "rail_timoshenko": Q(
        "-", "share of the F-rail's shear flexibility and rotary inertia (0 = Euler-Bernoulli)"
    ),
    "stable": Q("-", "the coupled system of the sample is stable (else its row is empty)"),
    "misfit": Q("-", "sum of squared relative errors over the fitted rows"),
    "objective": Q("-", "misfit plus the prior penalty"),
    "unknown": Q("-", "name of an unknown"),
    "part": Q("-", "part of an unknown's range (or a choice) in its misfit profile"),
    "least_misfit": Q("-", "least fit misfit of the design's points in that part"),
    "points": Q("-", "design points in that part"),
    "consistent": Q(
        "-",
        "a point in that part comes within 1 of the best misfit (one fit row at "
        "its tolerance edge)",
    ),
    "verdict": Q("-", "determined (one consistent part), or not determined by the fit rows"),
    "S1": Q("-", "first-order Sobol' index (of the row's logarithm where the row is positive)"),
    "S1_lo": Q("-", "lower end of its 95 % bootstrap interval"),
    "S1_hi": Q("-", "upper end of its 95 % bootstrap interval"),
    "ST": Q("-", "total Sobol' index"),
    "ST_lo": Q("-", "lower end of its 95 % bootstrap interval"),
    "ST_hi": Q("-", "upper end of its 95 % bootstrap interval"),
    "refused_runs": Q("-", "samples refused as unstable"),
    "scenario": Q("-", "combination of the categorical unknowns' choices (the load model)"),
    "order": Q("-", "total order of the polynomial chaos (least leave-one-out error)"),
    "terms": Q("-", "terms of the expansion"),
    "runs": Q("-", "stable runs the expansion is fitted to"),
    "log": Q("-", "the expansion is fitted to the logarithm of the row"),
    "cv_error": Q("-", "held-out mean squared error over the row's variance (1 - Q^2)"),
    "dominant": Q("-", "unknown with the largest total index"),
    "dominant_ST": Q("-", "its total index"),
    "dominant_half_width": Q("-", "half-width of its total index's 95 % bootstrap interval"),
    "converged": Q("-", "that half-width is within 0.05"),
    "mode": Q("-", "mode number (1-based)"),
    "freq_hz": Q("Hz", "natural frequency"),
    "kind": Q("-", "local (F-rail), global (bridge) or axial (along x, with composite beds only)"),
    "wavelength_m": Q("m", "wavelength of a local mode"),
    "rail_energy_share": Q("-", "share of the mode's kinetic energy in the F-rail lines"),
    "description": Q("-", "what the mode looks like"),
    "mode_type": Q("-", "overall or local F-rail (Table 2)"),
    "parameter": Q("-", "config key (Table 1)"),
    "value": Q("-", "its value, SI"),
    "source": Q(
        "-",
        "published, inferred, assumed or identified (parameter tables); the design "
        "a UQ sample belongs to, uq or identification (samples.csv)",
    ),
    "reason": Q("-", "why that value"),
    "reported row ids": Q(
        "row unit",
        "one column per id of paper/reported.yaml (bridge_defl_A, ...), in the row's unit",
    ),
}

QUANTITIES: dict[str, Quantity] = RUN | OTHER


def _pattern(template: str) -> re.Pattern[str]:
    """The regular expression of a template row's concrete keys."""
    parts = re.split(r"\{(\w+)\}", template)  # literal, field, literal, ...
    text = (re.escape(p) if k % 2 == 0 else f"(?P<{p}>{FIELDS[p]})" for k, p in enumerate(parts))
    return re.compile("".join(text) + r"\Z")


_TEMPLATES = {t: _pattern(t) for t in QUANTITIES if "{" in t}


def match(key: str) -> tuple[str, dict[str, str]] | None:
    """(row, fields) of a concrete key: its own row, else the template it instantiates (None:
    not declared)."""
    if key in QUANTITIES:
        return key, {}
    for template, pattern in _TEMPLATES.items():
        if found := pattern.match(key):
            return template, found.groupdict()
    return None


def describe(key: str, metrics: dict | None = None) -> Quantity:
    """The row of ``key`` with its fields in words; ``metrics`` (the config section) adds a
    band's range [Hz]. An undeclared key is refused."""
    found = match(key)
    if found is None:
        raise KeyError(f"result key {key!r} is not declared in maglev_bridge.quantities")
    row, fields = found
    q = QUANTITIES[row]
    if not fields:
        return q
    words = fields | {"line": LINES.get(fields.get("line", ""), ""), "range": ""}
    for group in ("acc_band", "force_band"):
        band = (metrics or {}).get(f"{group}s", {}).get(fields.get(group))
        if band is not None:
            words["range"] = f" ({band[0]:g}-{band[1]:g} Hz)"
    return replace(q, meaning=q.meaning.format(**words), label=q.label.format(**words))


def expand(template: str, values: dict[str, list]) -> list[str]:
    """The concrete keys of ``template`` over ``values`` (field -> its values; a number is
    written as ``f"{v:g}"``), the first field outermost."""
    keys = [template]
    for field in re.findall(r"\{(\w+)\}", template):
        text = [v if isinstance(v, str) else f"{v:g}" for v in values[field]]
        keys = [k.replace(f"{{{field}}}", v) for k in keys for v in text]
    return keys


def _values(lines: list[str], metrics: dict) -> dict[str, list]:
    return {"line": lines, "cutoff": metrics["lowpass"], "acc_band": list(metrics["acc_bands"]),
            "force_band": list(metrics["force_bands"])}  # fmt: skip


def run_keys(lines: list[str], metrics: dict) -> list[str]:
    """The keys of one run's metrics with the loaded ``lines`` (of ``LINES``) for the config
    section ``metrics`` (cut-offs, bands), in the table's order; a ``rail_`` row only with the
    F-rail."""
    values = _values(lines, metrics)
    return [k for t in RUN if not t.startswith("rail_") or "rail" in lines
            for k in expand(t, values)]  # fmt: skip


def clashes(metrics: dict) -> dict[str, list[str]]:
    """Band name -> the keys its rows would make that are already another row's (a band
    named ``peak`` makes ``rail_acc_peak_freq``, a key of the local-mode study)."""
    out: dict[str, list[str]] = {}
    for group in ("acc_band", "force_band"):
        for band in metrics[f"{group}s"]:
            values = _values(list(LINES), metrics) | {group: [band]}
            made = [k for t in RUN if f"{{{group}}}" in t for k in expand(t, values)]
            if taken := [k for k in made if k in QUANTITIES]:
                out[band] = taken
    return out


def study_columns(cutoffs: list) -> list[str]:
    """The run columns of a study table for the low-pass ``cutoffs`` (numbers or their key
    text), every line of ``LINES``."""
    values = {"line": list(LINES), "cutoff": list(cutoffs)}
    return [k for t in STUDY_COLUMNS for k in expand(t, values)]


def cutoffs(keys: list[str]) -> list[str]:
    """The low-pass cut-offs (key text) of a run's metric keys, in their order."""
    found = (match(k) for k in keys)
    return list(dict.fromkeys(f[1]["cutoff"] for f in found if f and "cutoff" in f[1]))


def unit_text(unit: str) -> str:
    """A unit as printed on figures and in the paper: ``m/s^2`` -> ``m/s²``."""
    return unit.replace("^2", "²").replace("^0.5", "^½")


def shown(key: str) -> tuple[float, str]:
    """(scale, unit) of ``key`` on figures and in the paper's tables."""
    q = describe(key)
    return q.shown or (1.0, q.unit)


def axis_label(key: str, words: str = "") -> str:
    """``words`` (default: the row's label) with the unit shown: ``bridge deflection [mm]``."""
    q = describe(key)
    return f"{words or q.label or key} [{unit_text(shown(key)[1])}]"
