# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Influence of the track structure on the vertical dynamic interaction of the LMS maglev train-bridge system — an open reproduction
#

# %% tags=["remove-input"]
import base64
import re
from pathlib import Path

import mistune
import pandas as pd
import yaml
from IPython.display import HTML, Markdown, display

from maglev_bridge import quantities as qty
from maglev_bridge.catalogue import PAPER
from maglev_bridge.pipeline import io
from maglev_bridge.report import placeholders, print_tables
from maglev_bridge.report.registry import FIGURES

ROOT = Path.cwd()
DECLARED = globals().get("DECLARED")  # rule paper's inputs (pipeline.paper.render_paper)
RESULTS = globals().get("RESULTS", "results")  # the config's results folder (pipeline.folders)
RES = ROOT / RESULTS


def have(rel):
    """Whether the paper reads ``rel`` of its results folder: declared by its rule (or, run by
    hand, there)."""
    return (RES / rel).exists() if DECLARED is None else f"{RESULTS}/{rel}" in DECLARED


cfg = yaml.safe_load((RES / "config/resolved.yaml").read_text())  # the config that ran
values = io.load_json(RES / "paper/values.json")  # derived numbers the prose quotes
modal = io.load_json(RES / "metrics/modal.json")
cases = cfg["paper"]["cases"]
A = io.load_json(RES / f"metrics/{cases[PAPER.track]}.json")
B = io.load_json(RES / f"metrics/{cases[PAPER.no_track]}.json")
local = io.load_json(RES / "metrics/local_modes.json")
_, meta_a = io.load_npz(RES / f"sim/{cases[PAPER.track]}.npz")
comparison = pd.read_csv(RES / "paper/comparison.csv")
differences = yaml.safe_load((ROOT / "paper/differences.yaml").read_text())
table1 = pd.read_csv(RES / "tables/table1.csv")
table2 = pd.read_csv(RES / "tables/table2.csv")
mm, kn = 1e3, 1e-3
REPORTED = io.reported_rows(ROOT / "paper/reported.yaml")  # the paper's values, typed once


def paper(*ids):
    """The paper's value(s) of reported rows, as printed (e.g. '1.85 / 1.87')."""
    return " / ".join(f"{REPORTED[i]['value']:g}" for i in ids)


lo, hi = REPORTED["local_band"]["value"]


CAPTIONS = {f.stem: f.caption for f in FIGURES.values()}  # report.registry: one caption each
SUPPLEMENT = {"Fig.": 0, "Table": 0}  # figures and tables the paper does not have: S1, S2, ...


def numbered(label, caption):
    """``caption`` as the paper numbers it ("Fig. 7. ..."), or the next "Fig. S1. ..." /
    "Table S1. ..." for one the paper does not have."""
    if re.match(rf"{label} \d+", caption):
        return caption
    SUPPLEMENT[label] += 1
    return f"{label} S{SUPPLEMENT[label]}. {caption}"


def figure(stem, extra=""):
    """A figure and its numbered registry caption (``extra``: words from this run's numbers),
    one block that a page break does not split."""
    data = base64.b64encode((RES / "figures" / f"{stem}.png").read_bytes()).decode()
    caption = numbered("Fig.", CAPTIONS.get(stem, FIGURES["sweep"].caption)
                       + (" " + extra if extra else ""))
    display(HTML(f'<figure class="paper-figure"><img src="data:image/png;base64,{data}" '
                 f'alt="{stem}"><figcaption>{inline(caption)}</figcaption></figure>'))


def inline(text):
    """Markdown of one paragraph as inline HTML (code, emphasis, links)."""
    return mistune.html(text).strip().removeprefix("<p>").removesuffix("</p>")


def shown(df, columns):
    """``columns`` of ``df`` as figures show them (``maglev_bridge.quantities``): in their
    display unit, headed by their label and unit."""
    scaled = df.assign(**{c: df[c] * qty.shown(c)[0] for c in columns})
    return scaled.rename(columns={c: qty.axis_label(c) for c in columns})


def table(df, caption, colour=None, uuid=None, styles=()):
    """A compact left-aligned table under its numbered caption, cells with 4 significant
    digits (``print_tables.cell``), laid out for print (``print_tables.layout``): on a
    landscape page when a portrait one is too narrow, in column groups that repeat the row
    keys when a landscape one is too; ``colour``: a row's style from the whole row."""
    page, groups = print_tables.layout(df)
    label = numbered("Table", caption)
    props = "text-align: left; vertical-align: top; padding: 2px 6px; font-size: 0.85em"
    for k, columns in enumerate(groups):
        styled = df[columns].style.format(print_tables.cell).format_index(
            print_tables.cell, axis=1).hide(axis="index").set_table_styles(
            [{"selector": "td, th", "props": props}, *styles])
        if colour is not None:
            styled = styled.apply(lambda row: [colour(df.loc[row.name])] * len(row), axis=1)
        if uuid is not None and k == 0:
            styled = styled.set_uuid(uuid)
        number = re.match(r"(Table S?\d+)\.", label).group(1)
        more = [c for c in columns if c not in print_tables.keys(df)]
        head = label if k == 0 else f"{number} (continued): {', '.join(map(str, more))}."
        wide = " wide" if page is print_tables.LANDSCAPE else ""
        display(HTML(f'<figure class="paper-table{wide}"><figcaption>{inline(head)}'
                     f"</figcaption>{styled.to_html()}</figure>"))


n_match = int((comparison["status"] == "match").sum())
n_ident = int((comparison["status_identified"] == "match").sum())
display(Markdown(
    f"*Regenerated by the maglev-bridge workflow from `{RESULTS}/`, the folder of the "
    f"configuration that ran (run `{cfg.get('run', 'default')}`); every file named below is in "
    "it.* Original: D. Wang, X. Li et al., Adv. Struct. Eng. (2019), "
    "doi:10.1177/1369433219854550. Every number and figure below is read from the files the "
    "Snakemake DAG wrote; nothing is typed in. Where our reproduction differs from the paper it "
    "says so, and why, in the last section."))
display(Markdown(
    f"**Summary.** With the configuration's own (inferred) parameters, {n_match} of "
    f"{len(comparison)} reported values are reproduced within the paper-derived tolerance; with "
    f"the set identified from the paper's two 80 Hz rows (*What the paper leaves open*), "
    f"{n_ident}. Every row that still differs names the measured mechanism and the results file "
    "that shows it (*Paper vs reproduced*)."))

# %% [markdown]
# ## 1. Model
#
# **Train** (eqs. 1-2). Three vehicles of five levitation modules, contiguous: the paper's
# *uniform load model*. Each module has the car-body share Z<sub>c</sub>, the frame pair
# Z<sub>s</sub> and its pitch θ<sub>s</sub>, air springs at ±d<sub>s</sub> and four force points
# (left + right magnet pairs) at spacing l<sub>s</sub>; the modules are uncoupled, so the train
# matrices are block-diagonal.
#
# **EMS force and control** (eqs. 3-6). f = k<sub>m</sub> (i / c)<sup>2</sup> per force point with
# k<sub>m</sub> = 2 μ<sub>0</sub> N<sup>2</sup> A / 4; the coil is current-driven with
# i = i<sub>0</sub> + k<sub>p</sub> Δc + k<sub>v</sub> v̂ + k<sub>a</sub> a (+ k<sub>i</sub> ∫Δc dt),
# the gap velocity v̂ estimated by a second-order complementary observer of the gap sensor and
# the magnet accelerometer a.
#
# **Track-bridge** (eqs. 7-8a). Finite elements (our own 3-D Timoshenko beam and a uz spring, in
# place of ANSYS BEAM188 and COMBIN14), modes to 150 Hz in modal co-ordinates with Rayleigh
# damping; the modes above enter as residual flexibility, and its pseudo-modes to 400 Hz with
# their own inertia (modal-truncation augmentation, Dickens, Nakagawa & Wittbrodt 1997). Model A: twin box girders, six diaphragms and one merged F-rail line per track on 21
# fasteners; the magnets act on the F-rail. Model B: the bridge alone; the magnets act on the
# girder. How each magnet force is applied is a configuration choice (`electromagnet.load_model`):
# spread uniformly over the magnet (the paper's *uniform load model*, the default) or as a point
# force at its centre (eq. 7 as printed). Either way the same shape gives the magnet's gap and
# its generalised load, so the coupling is reciprocal, and a magnet overlapping a free F-rail end
# loads only the part of the rail it covers. Discrete rail-pad dashpots, when the configuration
# gives them, enter as a full (non-proportional) modal damping matrix.
#
# **Solution** (eq. 9). Newmark average acceleration for modes and train, trapezoidal rule for the
# observers, and at each step a fixed-point iteration on the interaction forces.

# %% tags=["remove-input"]
bench = RES / f"benchmarks/simulate/{cfg['paper']['cases'][PAPER.track]}.tsv"
job = (
    f" (the whole job, reading and writing included, {pd.read_csv(bench, sep=chr(9))['s'].iloc[-1]:.1f}"
    f" s: `{bench.relative_to(ROOT)}`)"
    if bench.exists()
    else ""
)
display(Markdown(
    f"At the converged step dt = {meta_a['dt']:.3g} s the model-A run takes {meta_a['n_steps']} "
    f"steps{job} with "
    f"{meta_a['iterations_mean']:.2f} force iterations per step. Before integrating, the "
    "linearised coupled system with the train standing on the span is checked: its least-damped "
    f"mode is at {meta_a['stability']['least_damped_freq_hz']:.1f} Hz with "
    f"{100 * meta_a['stability']['least_damped_zeta']:.2f} % damping (model A), a lightly "
    "damped F-rail/magnet mode: above the observer's bandwidth its velocity estimate lags and "
    "feeds negative damping into the rail."))

# %% tags=["remove-input"]
conv_path = RES / "studies/convergence.csv"
if have("studies/convergence.csv"):
    conv = pd.read_csv(conv_path)
    ref_row = (conv["study"] == "dt") & (conv["dt"] == cfg["simulation"]["dt"])
    wide = (conv["study"] == "cut-off") & (conv["f_max"] > cfg["modal"]["f_max"])
    moves = []  # the largest relative move of the 80 Hz and force rows per study, each set
    cut_off_worst = {}  # truncation -> (largest move at the cut-off against 500 Hz, where)
    cols = ["bridge_acc80_max", "rail_acc80_max", "force_std", "force_local_amp"]
    for (which, model), g in conv.groupby(["set", "model"]):
        ref = g[ref_row.loc[g.index]].iloc[0]
        grid = g[g["study"] == "grid_step"].sort_values("grid_step")
        pairs = [("dt / 2", ref, g[(g["study"] == "dt") & (g["dt"] < ref["dt"])]),
                 ("shape step / 2", ref, g[g["study"] == "shape_step"]),
                 ("500 Hz + static", ref, g[wide.loc[g.index] & (g["truncation"] == "static")])]
        if len(grid) == 2:  # on an irregular guideway: its own reference
            pairs.append(("irregularity grid step / 2", grid.iloc[1], grid.iloc[:1]))
        for label, base, sel in pairs:
            other = sel.iloc[0]
            worst = max(abs(other[c] / base[c] - 1) for c in cols if pd.notna(base[c]))
            moves.append(f"{which} {model}, {label}: {100 * worst:.1f} %")
        reference = g[wide.loc[g.index] & (g["truncation"] == "static")].iloc[0]
        at_cut = g[(g["f_max"] == cfg["modal"]["f_max"]) & g["irregularity_seed"].isna()
                   & (g["dt"] == ref["dt"]) & (g["shape_step"] == ref["shape_step"])]
        for t, r in at_cut.groupby("truncation"):  # each truncation at the cut-off vs 500 Hz
            worst = max(abs(r.iloc[0][c] / reference[c] - 1)
                        for c in cols if pd.notna(reference[c]))
            if worst > cut_off_worst.get(t, (0.0, ""))[0]:
                cut_off_worst[t] = (worst, f"{which} {model}")
    conv["dt"] = conv["dt"].map(lambda x: f"{x:.3g} s")
    conv = shown(conv, [*cols, "bridge_defl_max", "force_low_amp"]).rename(
        columns={"f_max": qty.axis_label("f_max", "cut-off")})
    display(Markdown(
        "*Convergence of the 80 Hz peaks, the force metrics and the deflection* "
        "(`studies/convergence.csv`): each set and model at 2 dt, dt and dt / 2, with the "
        "shape table's step halved, and against a 500 Hz basis with and without the static "
        "correction of the modes above the cut-off (`modal.truncation`, README \"Modal "
        "truncation\"), and at the cut-off with each other truncation; on an irregular guideway, "
        "at the profile's table step and half it. Largest move of the 80 Hz peaks and force "
        "metrics against the configured run: " + "; ".join(moves) + ". At the "
        f"{cfg['modal']['f_max']:g} Hz cut-off against the 500 Hz basis with the static "
        "correction, the largest move over both sets and models is "
        + ", ".join(f"{100 * w:.1f} % with `{t}` ({where})"
                    for t, (w, where) in sorted(cut_off_worst.items(), key=lambda kv: kv[1][0]))
        + f" (configured: `{cfg['modal']['truncation']}`; the pseudo-modes below "
        f"{cfg['modal']['augmented_f_max']:g} Hz carry the F-rail modes that point loads drive "
        "dynamically above the cut-off)."))
    table(conv, "Convergence study: every numerical parameter halved or doubled, and the modal cut-off against a 500 Hz basis (`studies/convergence.csv`).")

# %% [markdown]
# ## 2. Calculation parameters (Table 1)
#
# The paper's Table 1 and Fig. 4 are lost. Every parameter below comes from the configuration
# file with its source: *published* (the paper or a cited source), *inferred* (calibrated or
# deduced, with the reason) or *assumed*.

# %% tags=["remove-input"]
shown = table1[table1["parameter"].str.match(r"(bridge|track|train|electromagnet|controller)\.")]
table(shown, "Table 1. Calculation parameters of the bridge, the F-rail track, the train, the electromagnets and the controller, as the configuration that ran states them, with unit and source (`tables/table1.csv`).")

# %% tags=["remove-input"]
br, tr, tn, em = cfg["bridge"], cfg["track"], cfg["train"], cfg["electromagnet"]
st = cfg["structures"][cfg["models"][PAPER.track]["structure"]]  # the paper's bridge
display(Markdown(
    "### The inferred parameters that matter most\n\n"
    f"* **Span {st['spans'][0]:g} m**: the only span that yields the reported "
    f"{paper('elements_B')} and {paper('elements_A')} elements with "
    f"{st['girder_dx']:g} m girder elements, {st['diaphragm_x'][1]:g} m diaphragm "
    f"spacing and {tr['support_spacing']:g} m rail beds.\n"
    f"* **Fastener stiffness {tr['k_support'] / 1e6:g} MN/m per rail bed**: the printed "
    "\"120 kN/m\" would let the F-rail sag about 0.2 m and bounce at 3 Hz; "
    f"{tr['k_support'] / 1e6:g} MN/m with {tr['m_track']:g} kg/m of track gives the "
    f"{lo:g}-{hi:g} Hz local band and the ~{paper('rail_local_defl_A')} mm local deflection the "
    "paper reports.\n"
    f"* **Girder section** ({br['girder']['mass']:g} kg/m, I = {br['girder']['I_vertical']:g} m^4, "
    f"shear area {br['girder']['shear_area_vertical']:g} m^2): calibrated to the "
    f"{paper('f1_model_A')} Hz fundamental with Timoshenko shear; the diaphragm's effective depth "
    f"({br['diaphragm']['depth']:g} m) sets the load sharing behind the "
    f"{paper('bridge_defl_B')} mm deflection.\n"
    "* **Train and controller**: masses, air springs and gains derived in `docs/derivations.md` (Table 1 "
    f"above); the body bounce lies at the Fig. 12 peak ({paper('force_peak_1p7')} Hz). Magnets "
    f"of {tn['l_s']:g} m fill the {tn['module_pitch']:g} m module pitch, as the uniform "
    "load model implies."))

# %% [markdown]
# ## 3. Modal analysis

# %% tags=["remove-input"]
figure("fig05_fe_models", f"A has {modal['elements_A']} elements, B {modal['elements_B']} "
       f"(paper: {paper('elements_A', 'elements_B')}).")
display(Markdown(
    f"The fundamental vertical bending frequency is {modal['f1_A']:.3f} Hz in model A and "
    f"{modal['f1_B']:.3f} Hz in model B (paper: {paper('f1_model_A')} Hz). The lowest F-rail local mode is at "
    f"{modal['first_local']:.1f} Hz; the {modal['n_local_below']} local modes below "
    f"{modal['band_below']:.0f} Hz span {modal['local_band'][0]:.1f}-"
    f"{modal['local_band'][1]:.1f} Hz, densest inside the paper's {lo:g}-{hi:g} Hz, where no "
    "bridge mode lies."))
table(table2, "Table 2. Typical overall modes of A and B and six local F-rail modes of A (`tables/table2.csv`).")
figure("fig06_modal_distribution", f"Modes up to {cfg['modal']['fig06_f_max']:g} Hz.")
figure("fig13_local_modes", "The modes nearest to wavelengths of "
       + ", ".join(f"{w:g}" for w in cfg["modal"]["fig13_wavelengths"]) + " m.")

# %% [markdown]
# ## 4. Dynamic responses at 100 km/h

# %% tags=["remove-input"]
display(Markdown(
    f"**Deflections.** The mid-span bridge deflection is {A['bridge_defl_max'] * mm:.3f} mm in A "
    f"and {B['bridge_defl_max'] * mm:.3f} mm in B (paper {paper('bridge_defl_A', 'bridge_defl_B')} mm). The F-rail deflects "
    f"{A['rail_defl_max'] * mm:.3f} mm overall (paper {paper('rail_defl_A')} mm), of which "
    f"{A['rail_local_defl_max'] * mm:.3f} mm, {100 * A['rail_local_share']:.1f} %, is its local "
    f"deformation (paper {paper('rail_local_defl_A')} mm, {paper('rail_local_share')} %)."))
figure("fig07_deflections")
figure("fig08_rail_local_deflection")
display(Markdown(
    f"**Accelerations.** After a 20 Hz low-pass the bridge reaches "
    f"{A['bridge_acc20_max']:.4f} m/s² in A and {B['bridge_acc20_max']:.4f} m/s² in B (paper "
    f"{paper('bridge_acc20_A', 'bridge_acc20_B')}), the F-rail {A['rail_acc20_max']:.3f} m/s² "
    f"(paper {paper('rail_acc20_A')}). The bridge "
    f"spectrum peaks at {A['bridge_acc_fundamental_freq']:.2f} Hz (A) and "
    f"{B['bridge_acc_fundamental_freq']:.2f} Hz (B), the first bending mode, larger in A. After "
    f"an 80 Hz low-pass: bridge {A['bridge_acc80_max']:.3f} (A) and {B['bridge_acc80_max']:.4f} "
    f"m/s² (B), F-rail {A['rail_acc80_max']:.2f} m/s² (paper {paper('bridge_acc80_A', 'bridge_acc80_B', 'rail_acc80_A')}): model A has "
    f"a distinct peak at {A['bridge_acc_local_freq']:.1f} Hz, model B none."))
figure("fig09_accelerations_20hz")
figure("fig10_accelerations_80hz")
channel = {"bridge_acc_end_share": "bridge acceleration", "rail_acc_end_share": "F-rail "
           "acceleration", "force_end_share": "suspension force"}
ringing = [f"{channel[k]} of {c}" for c, m in ((PAPER.track, A), (PAPER.no_track, B)) for k in m["end_share_warnings"]]
display(Markdown(
    f"**Record length.** Each record ends {cfg['simulation']['free_vibration']:g} s after the "
    f"tail leaves the structure (`simulation.free_vibration`), and the spectra treat it as a "
    f"transient that has come to rest. Over the last period of its fundamental the bridge "
    f"acceleration is then still at {100 * A['bridge_acc_end_share']:.0f} % (A) and "
    f"{100 * B['bridge_acc_end_share']:.0f} % (B) of its peak, the F-rail's at "
    f"{100 * A['rail_acc_end_share']:.1f} %, the suspension force at "
    f"{100 * A['force_end_share']:.1f} / {100 * B['force_end_share']:.1f} % of its largest "
    "swing (`*_end_share` in `metrics/<case>.json`). "
    + (f"**Above `metrics.ringing_limit` ({100 * cfg['metrics']['ringing_limit']:g} %): the "
       + ", ".join(ringing) + ".** Their spectra are of a record cut while it rings. "
       if ringing else "")
    + "A spectral amplitude (2 |X| / N) of a transient falls as 1 / N when the record grows, so "
    "the amplitude rows are those of this record length, like the paper's of its own."))
front_holds = A["force_std_front"] > B["force_std_front"] and A["gap_std_front"] > B["gap_std_front"]
front_pair = (
    f"The leading module's front pair, which meets the structure first: force std "
    f"{A['force_std_front']:.1f} / {B['force_std_front']:.1f} N, gap std "
    f"{A['gap_std_front'] * 1e6:.1f} / {B['gap_std_front'] * 1e6:.1f} µm (A / B); the order "
    f"A > B {'holds on both pairs' if front_holds else 'does not hold on the front pair'}.")
display(Markdown(
    f"**Suspension force and gap** (force point 0: the rear magnet pair of the leading module; "
    f"the paper does not say which point its Figs. 11, 12 and 16 show). Both fluctuate around the rated "
    f"{A['force_rated'] * kn:.2f} kN and {A['gap_rated'] * mm:.1f} mm, more in A: standard "
    f"deviations {A['force_std']:.1f} / {B['force_std']:.1f} N and {A['gap_std'] * 1e6:.1f} / "
    f"{B['gap_std'] * 1e6:.1f} µm (A / B). The force spectrum peaks at "
    f"{A['force_low_freq']:.2f} Hz (A) and {B['force_low_freq']:.2f} Hz (B), the car-body "
    f"bounce (paper {paper('force_peak_1p7')} Hz); in model A's F-rail band the largest force line is at "
    f"{A['force_local_freq']:.1f} Hz ({A['force_local_amp']:.2f} N, "
    f"{A['force_local_prominence']:.1f}x its neighbourhood). " + front_pair))
figure("fig11_force_gap")
figure("fig12_force_spectra")
rail_ends_case = cfg["paper"].get("rail_ends_case")
if rail_ends_case and have(f"metrics/{rail_ends_case}.json"):
    from maglev_bridge.structure.bridge import bed_pieces

    rail_ends = bed_pieces(st, cfg["track"])[0]
    cont = io.load_json(RES / f"metrics/{rail_ends_case}.json")
    display(Markdown(
        f"**Rail ends.** The FE model's F-rail ends at {rail_ends[0]:g} and "
        f"{rail_ends[1]:g} m on the span (the {paper('elements_A')} elements imply it). Run again with the rail continuing over rigid approach beds "
        "(`track.rail_ends: continuous`), model A's leading-point force fluctuates with standard "
        f"deviation {cont['force_std']:.1f} N instead of {A['force_std']:.1f} N, its bridge "
        f"acceleration after the 20 Hz low-pass is {cont['bridge_acc20_max']:.4f} instead of "
        f"{A['bridge_acc20_max']:.4f} m/s², and the F-rail's after the 80 Hz low-pass "
        f"{cont['rail_acc80_max']:.3f} instead of {A['rail_acc80_max']:.3f} m/s²: that much of "
        "model A's response comes from the magnets arriving at and leaving free rail ends."))
    figure("fig11_force_gap_rail_ends")

# %% [markdown]
# ## 5. Causal analysis: the local F-rail modes

# %% tags=["remove-input"]
rows = []
for wl, s in local["wavelengths"].items():
    rows.append({"target wavelength [m]": float(wl), "mode wavelength [m]": s["wavelength"],
                 "mode freq [Hz]": s["freq"][0], "v/λ [Hz]": s["excitation_freq"],
                 "F-rail acc. peak [Hz]": s["rail_acc_peak_freq"],
                 "acc. edge / covering": max(s["rail_acc_max_entering"],
                                             s["rail_acc_max_leaving"])
                 / s["rail_acc_max_covering"],
                 "load edge / covering": max(s["load_max_entering"], s["load_max_leaving"])
                 / s["load_max_covering"]})
table(pd.DataFrame(rows), "Single local modes in the full run of model A: the mode nearest each target wavelength, its excitation frequency v/λ, the F-rail acceleration peak, and the largest acceleration and generalised load while the train enters or leaves, over those while it covers the span (`metrics/local_modes.json`).")
display(Markdown(
    "Each local mode is loaded by the moving magnets through its sinusoidal shape: while the "
    "uniform train covers the span, the positive and negative lobes cancel and the generalised "
    "load is small; entering and leaving, the load front sweeps the lobes and the mode responds "
    "at f = v/λ (eq. 10), e.g. "
    f"{local['wavelengths']['7.2']['rail_acc_peak_freq']:.2f} Hz for the 7.2 m mode (paper "
    f"{paper('rail_acc_peak_7p2')} Hz, v/λ = {local['wavelengths']['7.2']['excitation_freq_nominal']:.2f} Hz)."))
figure("fig14_local_mode_accelerations", "The modes nearest to "
       + " and ".join(f"{w:g}" for w in cfg["paper"]["fig14_wavelengths"]) + " m.")
figure("fig15_generalised_loads")
figure("fig16_single_mode_force")

# %% [markdown]
# ## 6. Conclusions (as reproduced)
#
# * The F-rail's local deformation is a fifth of its total deflection and cannot be ignored.
# * Model A's F-rail has a dense local band that the bridge does not have; it makes the bridge and
#   the suspension force respond between 55 and 75 Hz, where model B is quiet.
# * The local modes are excited periodically at v/λ as the train enters and leaves the span,
#   which raises the low-frequency F-rail response.
# * A bridge-only model (B) underestimates the bridge's high-frequency vibration: the
#   train-track-bridge model (A) should be used.

# %% tags=["remove-input"]
ident_cmp = comparison.set_index("id")
if "identified" in ident_cmp:
    display(Markdown(
        "* How large that high-frequency response is depends on what the paper leaves open, "
        "above all on how the magnet forces are applied (section 8): after the 80 Hz low-pass "
        f"the bridge of model A reaches {A['bridge_acc80_max']:.3f} m/s² with forces spread over "
        f"the magnets and {ident_cmp.loc['bridge_acc80_A', 'identified']} m/s² with point forces "
        f"and the identified damping (paper {paper('bridge_acc80_A')})."))

# %% [markdown]
# ## 7. Extended studies
#
# Beyond the paper: each study is one entry of the configuration's `studies` section and one
# Snakemake rule.

# %% tags=["remove-input"]
studies_dir = RES / "studies"
if have("studies/speed_sweep.csv"):
    sweep = pd.read_csv(studies_dir / "speed_sweep.csv")
    a = sweep[sweep["model"] == PAPER.track].set_index("speed_kmh")
    b = sweep[sweep["model"] == PAPER.no_track].set_index("speed_kmh")
    sv = values["speed_sweep"]
    worst, near = sv["worst_speed_kmh"], sv["nearest_resonance"]
    display(Markdown(
        f"**Speed sweep** ({sweep['speed_kmh'].min():.0f}-{sweep['speed_kmh'].max():.0f} km/h). "
        f"The bridge deflection barely grows with speed (DAF at most {sweep['daf'].max():.3f}: "
        "the 25 m span's f1 = 7 Hz is far above the span-passage frequency). The 20 Hz bridge "
        f"acceleration reaches {a['bridge_acc20_max'].max():.3f} (A) and "
        f"{b['bridge_acc20_max'].max():.3f} m/s² (B) at most. The F-rail's 80 Hz "
        f"acceleration ranges over {a['rail_acc80_max'].min():.2f}-"
        f"{a['rail_acc80_max'].max():.2f} m/s², largest at {worst:.0f} km/h"
        + (f"; the nearest predicted resonance speed is {near['speed_kmh']:.0f} km/h "
           f"({near['label']})" if near else
           f"; no predicted resonance speed lies within {sv['window_kmh']:g} km/h of it")
        + f". Model A fluctuates more than B at "
        f"{int((a['force_std'] > b['force_std']).sum())} of {len(a)} speeds."))
    figure("study_speed_sweep")
if have("studies/irregularity.csv"):
    irr = pd.read_csv(studies_dir / "irregularity.csv")
    rough = irr[irr["seed"].notna()].groupby("model")
    smooth = irr[irr["seed"].isna()].set_index("model")
    display(Markdown(
        f"**Random guideway irregularity** (FRA vertical-profile PSD, class 6, wavelengths 1-80 m, "
        f"{rough.ngroups and int(rough.size().iloc[0])} seeds per model). The suspension force "
        f"fluctuates {rough['force_std'].mean()[PAPER.track] / smooth.loc[PAPER.track, 'force_std']:.1f}x (A) and "
        f"{rough['force_std'].mean()[PAPER.no_track] / smooth.loc[PAPER.no_track, 'force_std']:.1f}x (B) more than on the "
        "smooth guideway, while the bridge's deflection and accelerations change by a few per "
        "cent: the levitation control tracks the long waves, and the short waves are filtered by "
        "the magnet length."))
    figure("study_irregularity", f"{len(cfg['studies']['irregularity']['seeds'])} profiles per "
           "model.")
if have("studies/track_parameters.csv"):
    tp = pd.read_csv(studies_dir / "track_parameters.csv")
    table(tp[["variant", "k_support", "support_spacing", "local_min_hz", "local_median_hz",
              "rail_local_share", "bridge_acc_local_amp", "rail_acc80_max", "force_local_amp"]],
          "Track parameters: fastener stiffness and rail-bed spacing against the local band, the local deflection share and the responses (`studies/track_parameters.csv`).")
    base = tp[(tp["k_support"] == cfg["track"]["k_support"])
              & (tp["support_spacing"] == cfg["track"]["support_spacing"])].iloc[0]
    loudest = tp.loc[tp["bridge_acc_local_amp"].idxmax()]
    display(Markdown(
        "**Track parameters** (model A, 100 km/h, default load model). Stiffer fasteners or "
        "closer rail beds raise the F-rail's local band (median "
        f"{tp['local_median_hz'].min():.0f}-{tp['local_median_hz'].max():.0f} Hz) and shrink "
        f"its local deflection share ({100 * tp['rail_local_share'].max():.0f} to "
        f"{100 * tp['rail_local_share'].min():.0f} %). The bridge's 55-75 Hz response is "
        + ("largest at the default itself" if loudest["variant"] == base["variant"]
           else f"largest for {loudest['variant']}")
        + f" ({loudest['bridge_acc_local_amp']:.4f} m/s²; default "
        f"{base['bridge_acc_local_amp']:.4f}); the F-rail's 80 Hz acceleration spans "
        f"{tp['rail_acc80_max'].min():.2f}-{tp['rail_acc80_max'].max():.2f} m/s² across the "
        f"variants (default {base['rail_acc80_max']:.2f})."))
    figure("study_track_parameters", f"Left at {cfg['track']['support_spacing']:g} m spacing, "
           f"right at {cfg['track']['k_support'] / 1e6:g} MN/m.")
from maglev_bridge.analysis.studies import structure_ratios

# the study rows held to the tolerance of the paper's row of the same quantity
rows = {"bridge_defl_max": "bridge_defl_A", "bridge_acc20_max": "bridge_acc20_A",
        "bridge_acc80_max": "bridge_acc80_A", "rail_acc20_max": "rail_acc20_A",
        "rail_acc80_max": "rail_acc80_A"}
words = {m: qty.describe(m).label for m in [*rows, "force_std", "gap_std"]}
tolerances = {m: REPORTED[r]["tolerance"]["rel"] for m, r in rows.items()}
if have("studies/viaduct.csv"):
    vt = pd.read_csv(studies_dir / "viaduct.csv", keep_default_na=False)
    spans = vt.drop_duplicates("model").set_index("model")
    multi = spans[spans["n_spans"] > 1]
    alone = spans[(spans["n_spans"] == 1) & spans["span_m"].isin(multi["span_m"])]
    free, cont = (alone[alone["rail_ends"] == e].index for e in ("free", "continuous"))

    def against(reference):
        """(ratio ranges, metrics beyond the paper row's tolerance) of the viaduct over one."""
        by = structure_ratios(vt, multi.index[0], reference, tolerances).groupby(
            "metric", sort=False)
        ranges = "; ".join(f"{words[m]} x{g['ratio'].min():.2f}-{g['ratio'].max():.2f}"
                           for m, g in by)
        return ranges, [m for m, g in by if g["beyond"].any()]

    if len(multi) and len(free):
        viaduct, v0, v1 = multi.index[0], vt["speed_kmh"].min(), vt["speed_kmh"].max()
        ranges, beyond = against(free[0])
        text = (
            f"**A viaduct against a single span** ({v0:.0f}-{v1:.0f} km/h, single track). "
            f"`{viaduct}` is {int(spans.loc[viaduct, 'n_spans'])} simply supported "
            f"{spans.loc[viaduct, 'span_m']:g} m girders in sequence with the F-rail running on "
            "over the joints, its responses taken at the middle span's centre; "
            f"`{free[0]}` is the same girder alone with the paper's free F-rail ends on the "
            f"span. Viaduct over single span: {ranges}. "
            + ("Beyond the tolerance the paper's row of that quantity is held to: "
               + ", ".join(f"{words[m]} ({100 * tolerances[m]:.0f} %)" for m in beyond) + ". "
               if beyond else "Every ratio lies within the tolerance of the paper's row of "
               "that quantity. "))
        if len(cont) and beyond:
            ranges_c, beyond_c = against(cont[0])
            explained = [m for m in beyond if m not in beyond_c]
            text += (
                f"Against `{cont[0]}`, the same span with the rail running on over rigid "
                f"approach beds (the free ends switched off): {ranges_c}. "
                + (f"The free rail ends of the single-span model (the paper's) account for "
                   f"{', '.join(words[m] for m in explained)}" if explained else
                   "The free rail ends account for none of them")
                + (f"; {', '.join(words[m] for m in beyond_c)} still differ beyond the "
                   "tolerance with a continuous rail: the neighbouring girders, not isolated "
                   "further here." if beyond_c else "."))
        display(Markdown(text + " Each structure is one entry of the configuration's "
                         "`structures` section and one of `models`, without code."))
        figure("study_viaduct", "Models: " + ", ".join(
            f"`{m}`: {int(r['n_spans'])} x {r['span_m']:g} m"
            + (f", {r['rail_ends']} rail" if r["rail_ends"] else "") for m, r in spans.iterrows())
            + ".")


def vehicle_ratios(table, other, reference):
    """``structure_ratios`` of vehicle ``other`` over ``reference`` on each model of a sweep
    table (column ``on``): the paper rows' metrics with their tolerance, force and gap std
    without one (never flagged)."""
    out = []
    for model, g in table.groupby("model", sort=False):
        g = g.drop(columns="model").rename(columns={"vehicle": "model"})
        held = structure_ratios(g, other, reference, tolerances)
        free = structure_ratios(g, other, reference, dict.fromkeys(("force_std", "gap_std"), float("inf")))
        out.append(pd.concat([held, free]).assign(on=model))
    return pd.concat(out)


def ratio_range(ratios):
    """'x0.98-1.02', or 'x1.07' where both ends print alike."""
    lo, hi = f"{ratios.min():.2f}", f"{ratios.max():.2f}"
    return f"x{lo}" if lo == hi else f"x{lo}-{hi}"


def ratio_words(r):
    """'label x0.98-1.02 (A), ...' per metric of ``vehicle_ratios`` over the models."""
    return "; ".join(
        f"{words[m]} " + ", ".join(f"{ratio_range(g['ratio'])} ({on})"
                                   for on, g in gm.groupby("on", sort=False) if g["ratio"].notna().any())
        for m, gm in r.groupby("metric", sort=False))


for name, spec in cfg.get("sweeps", {}).items():  # the config's sweeps
    if not have(f"studies/{name}.csv"):
        continue
    sw = pd.read_csv(studies_dir / f"{name}.csv")
    if name != "vehicles" or "vehicle" not in sw.columns:
        table(sw, f"Sweep `{name}` (`studies/{name}.csv`).")
        figure(f"study_{name}")
        continue
    reference = cfg["vehicle"]
    passive = [v for v in spec["vehicles"] if cfg["vehicles"][v].get("levitation") == "passive"]
    others = [v for v in spec["vehicles"] if v not in (reference, *passive)]
    v0, v1 = sw["speed_kmh"].min(), sw["speed_kmh"].max()
    text = [f"**Vehicles** (`studies/{name}.csv`, {v0:.0f}-{v1:.0f} km/h, models "
            + ", ".join(dict.fromkeys(sw["model"])) + f"), each over the paper's train "
            f"`{reference}`, as ratios over the speeds."]
    for v in others:
        text.append(f"`{v}`: {ratio_words(vehicle_ratios(sw, v, reference))}.")
    for v in passive:
        r = vehicle_ratios(sw, reference, v)
        beyond = r[r["beyond"]]
        text.append(
            f"The active gap control over its passive idealisation `{v}` (each force point "
            "the closed loop's linearised spring and dashpot, same masses and air springs): "
            f"{ratio_words(r)}. "
            + ("Beyond the tolerance of the paper's row of that quantity, so the control "
               "itself changes it: " + "; ".join(
                   f"{words[m]} on {on} ({100 * g['tolerance'].iloc[0]:.0f} %): up to "
                   f"x{g.loc[(g['ratio'] - 1).abs().idxmax(), 'ratio']:.2f} at "
                   f"{g.loc[(g['ratio'] - 1).abs().idxmax(), 'speed_kmh']:.0f} km/h"
                   for (m, on), g in beyond.groupby(["metric", "on"], sort=False)) + "."
               if len(beyond) else "Every ratio lies within the tolerance of the paper's row "
               "of that quantity: a passive suspension of the same stiffness gives the same "
               "numbers."))
    display(Markdown(" ".join(text)))
    figure(f"study_{name}", "Vehicles: " + ", ".join(f"`{v}`" for v in spec["vehicles"]) + ".")

# any other study of the catalogue the config runs: its table and its figure, captioned there
from maglev_bridge.catalogue import STUDIES

for name in cfg.get("studies", {}):
    if name not in ("speed_sweep", "irregularity", "track_parameters", "viaduct",
                    "composite_action") and have(
            f"studies/{name}.csv"):
        display(Markdown(f"**Study `{name}`** (`studies/{name}.csv`)."))
        table(pd.read_csv(studies_dir / f"{name}.csv"), f"Study `{name}` (`studies/{name}.csv`).")
        figure(STUDIES[name].stem)


# %% [markdown]
# ## 8. What the paper leaves open
#
# The paper does not give how each EMS force is applied (eq. 7 as printed: a point force at the
# magnet centre; the paper's *uniform load model*: spread over the magnet), nor rail-pad
# damping, the Rayleigh damping, the magnet length or the observer bandwidth. Each is an
# *unknown* of the configuration's `identification` section, with a plausible range and its
# source. The DAG fits them to the paper's two model-A 80 Hz rows (the best point of a
# Latin-hypercube design per load model and of the sensitivity study's Sobol' points, refined by
# bounded Nelder-Mead; a weak prior keeps the set near the configuration's values where the data
# do not decide) and runs that Sobol' sensitivity study over the same ranges, once per load
# model: a modelling choice is a scenario with its own answer, not a random input.

# %% tags=["remove-input"]
ident_path = RES / "identification/identified.yaml"
if have("identification/identified.yaml"):
    found = yaml.safe_load(ident_path.read_text())
    spec = cfg["identification"]["unknowns"]
    rows = []
    verdicts = {}
    if have("identification/identifiability.csv"):
        profile = pd.read_csv(RES / "identification/identifiability.csv")
        verdicts = profile.groupby("unknown")["verdict"].first().to_dict()
    for name, value in found["identified"].items():
        u = spec[name]
        rng = u.get("range") or u.get("choices")
        rows.append({"unknown": name, "config key": u["key"], "range": str(rng),
                     "identified": value, "by the fit rows": verdicts.get(name, ""),
                     "source of the range": u["source"]})
    table(pd.DataFrame(rows), "The unknowns of the paper, their ranges and sources, the identified values and what the two fit rows tell about each (`identification/identified.yaml`, `identifiability.csv`).")
    if verdicts:
        loose = [n for n, v in verdicts.items() if v != "determined"]
        display(Markdown(
            "*What the two fit rows determine* (`identification/identifiability.csv`): "
            "for each unknown, the least fit misfit of the design's points in each fifth of its "
            "range (each choice), the others free. An unknown is determined when only one part "
            "holds a point within 1 of the best misfit (one fit row at its tolerance edge). "
            f"Not determined by the fit rows: {', '.join(loose) if loose else 'none'}; the "
            "design found points as good as the best in two or more parts of their ranges, so "
            "their identified values are one point of a valley, kept near the configuration's "
            "values by the prior."))
    fit = pd.read_csv(RES / "identification/fit.csv")
    display(Markdown(
        f"*Identified set* ({found['evaluations']} coupled evaluations of both models). Fit "
        f"misfit {found['misfit']:.2f} against {found['misfit_default']:.1f} for the default set "
        "(1 = one row at the edge of its tolerance):"))
    table(fit, "The fit rows on the identified and the default sets (`identification/fit.csv`).")
    spread = values["reasons"]["design"]["spread"]  # pipeline.paper_values.design_ranges
    l_lo, l_hi = next(u["range"] for u in cfg["identification"]["unknowns"].values()
                      if u["key"] == "train.l_s")
    bed = cfg["track"]["support_spacing"]
    display(Markdown(
        "Over the whole design, the spread load reaches at most "
        f"{spread['bridge_acc80_A']['max']:.3f} m/s² (bridge) and "
        f"{spread['rail_acc80_A']['max']:.2f} m/s² (F-rail) after the 80 Hz low-pass "
        f"(paper {paper('bridge_acc80_A', 'rail_acc80_A')}): spreading each force over its "
        f"{l_lo:g}-{l_hi:g} m magnet filters out rail-bed passing (harmonic k of v/{bed:g} m by "
        f"sinc(π k l_s / {bed:g} m)), so the paper's 80 Hz values need point forces, as eq. (7) "
        "is printed."))
    lines = values["identified_bridge_lines"]
    f_top, a_top = lines["top"]["freq"], lines["top"]["amplitude"]
    f_loc, a_loc = lines["local"]["freq"], lines["local"]["amplitude"]
    module_rate, nearest = lines["module_rate"], lines["nearest_mode"]
    display(Markdown(
        f"*What carries the identified set's {lines['band'][1]:g} Hz bridge response.* Its "
        f"largest line above {lines['band'][0]:g} Hz is at {f_top:.1f} Hz ({a_top:.4f} m/s²) = "
        f"{f_top / module_rate:.2f} x the "
        f"module-passing rate v / {cfg['train']['module_pitch']} m = {module_rate:.2f} Hz: the "
        f"gaps between {found['identified']['magnet_length']:.3g} m magnets excite mode "
        f"{int(nearest['mode'])} ({nearest['freq_hz']:.1f} Hz, {nearest['description']}, "
        f"{100 * nearest['rail_energy_share']:.0f} % of its energy in the F-rail). The F-rail's "
        f"local band adds a line at {f_loc:.1f} Hz ({a_loc:.4f} m/s²). So the fit reaches the "
        "paper's bridge value partly through load-gap passing on the rail-coupled third bending "
        "pair, not through the local band alone."))
    figure("fig10_accelerations_80hz_identified")
    figure("fig12_force_spectra_identified")
bands_path = RES / "uq/bands.csv"
if have("uq/bands.csv"):
    bands = pd.read_csv(bands_path)
    samples = pd.read_csv(RES / "uq/samples.csv")
    indices = pd.read_csv(RES / "uq/indices.csv")
    models = pd.read_csv(RES / "uq/surrogates.csv")
    numeric = bands[bands["paper"].notna()]
    per = samples.groupby("scenario").size()
    sources = samples.groupby("source").size()
    inside = numeric.groupby("scenario")["inside"].agg(["sum", "size"])
    display(Markdown(
        f"**Uncertainty bands, per load model.** {len(samples)} coupled runs of both models: "
        + ", ".join(f"{n} with {sc} loads" for sc, n in per.items())
        + f" ({sources.get('uq', 0)} from the UQ's scrambled Sobol' points, the same in each "
        f"scenario, and the identification's {sources.get('identification', 0)} design runs; "
        f"{int((samples['stable'] == 0).sum())} refused as linearly unstable). The paper's "
        "value lies inside the 5-95 % band for "
        + "; ".join(f"{int(r['sum'])} of {int(r['size'])} numeric rows with {sc} loads"
                    for sc, r in inside.iterrows()) + "."))
    for column, which in (("band_flag", "default"), ("band_flag_identified", "identified")):
        flagged = bands[bands.get(column, pd.Series(dtype=str)).fillna("") != ""]
        if len(flagged):
            display(Markdown(
                f"*Where the {which} set's status and the band of its own load model "
                f"({flagged['scenario'].iloc[0]}) disagree:* " + "; ".join(
                    f"{r.id} ({r[column]}; band {r.p05:.4g}-{r.p95:.4g}, paper {r.paper:g})"
                    for _, r in flagged.iterrows()) + ". A match inside the tolerance is then "
                "no evidence that the model holds the paper's value over the unknowns' ranges."))
    figure("uq_forest")
    missed = models[~models["converged"]]
    display(Markdown(
        "*Which unknown drives which row.* The indices come from a polynomial-chaos surrogate "
        "per row and load model (Legendre, total order up to "
        f"{cfg['uq']['surrogate']['max_order']}, chosen by leave-one-out error; fitted to the "
        "row's logarithm, so they apportion its relative variation), validated on "
        f"{cfg['uq']['surrogate']['folds']} held-out folds, with 95 % intervals from "
        f"{cfg['uq']['surrogate']['bootstrap']} bootstrap refits. The held-out error (1 - Q²) "
        f"has median {models['cv_error'].median():.3f}. The dominant total index is known to "
        f"±0.05 for {int(models['converged'].sum())} of {len(models)} rows; not for "
        + "; ".join(f"{r.id} with {r.scenario} loads (±{r.dominant_half_width:.3f}, held-out "
                    f"error {r.cv_error:.2f})" for r in missed.itertuples())
        + ". Those are the rows the quadratic surrogate does not hold; doubling the Sobol' "
        "runs (measured, docs/model.md) did not narrow them."))
    top = (indices.sort_values("ST", ascending=False).groupby(["id", "scenario"]).head(2)
           .sort_values(["id", "scenario", "ST"], ascending=[True, True, False]))
    top = top.assign(**{"ST (95 %)": [f"{r.ST:.3f} ({r.ST_lo:.3f}-{r.ST_hi:.3f})"
                                      for r in top.itertuples()],
                        "S1 (95 %)": [f"{r.S1:.3f} ({r.S1_lo:.3f}-{r.S1_hi:.3f})"
                                      for r in top.itertuples()]})
    form = [n for n, u in cfg["identification"]["unknowns"].items()
            if u["source"].startswith("model form")]
    if form:
        rows80 = ["bridge_acc80_A", "rail_acc80_A", "bridge_acc80_B", "bridge_defl_A"]
        by_form = indices[indices["unknown"].isin(form) & indices["id"].isin(rows80)]
        display(Markdown(
            "*Model form.* " + ", ".join(f"`{n}`" for n in form) + " (0 = Euler-Bernoulli, 1 = "
            "the inferred Timoshenko section) join the unknowns, so the bands cover the beam "
            "theory too. Their total indices (95 % interval): " + "; ".join(
                f"{r.unknown} on {r.id}, {r.scenario}: {r.ST:.2f} ({r.ST_lo:.2f}-{r.ST_hi:.2f})"
                for r in by_form.sort_values(["unknown", "id", "scenario"]).itertuples())
            + "."))
    euler = cfg["paper"].get("euler_cases", {})
    if euler and all(have(f"metrics/{c}.json") for c in euler.values()):
        eb = {m: io.load_json(RES / f"metrics/{c}.json") for m, c in euler.items()}
        tm = {m: io.load_json(RES / f"metrics/{c}.json") for m, c in cfg["paper"]["cases"].items()}
        moves = [(w, eb[m][k] / tm[m][k] - 1) for w, m, k in (
            ("bridge 80 Hz, A", PAPER.track, "bridge_acc80_max"), ("F-rail 80 Hz", PAPER.track, "rail_acc80_max"),
            ("bridge 80 Hz, B", PAPER.no_track, "bridge_acc80_max"), ("deflection, A", PAPER.track, "bridge_defl_max"))]
        display(Markdown(
            "The Euler-Bernoulli limit itself (cases " + ", ".join(
                f"`{c}`" for c in euler.values()) + ", default set, `metrics/`) against "
            "the Timoshenko models: "
            + ", ".join(f"{w} {100 * v:+.1f} %" for w, v in moves)
            + ". An independent Euler-Bernoulli implementation (outside this repository, "
            "reported in December 2026 with the request for these unknowns) differed from ours "
            "by 20-35 % on model A's 80 Hz rows; "
            + ("the beam theory alone moves them by as much here, so it accounts for a "
               "difference of that size."
               if max(abs(v) for _, v in moves[:2]) >= 0.2 else
               "the beam theory alone moves them less here: the rest is unexplained.")))
    display(Markdown("The two largest total indices per row and load model:"))
    table(top[["id", "scenario", "unknown", "ST (95 %)", "S1 (95 %)"]], "Sensitivity: the two largest total Sobol' indices per reported row and load model, with their 95 % bootstrap intervals (`uq/indices.csv`).")

if have("studies/composite_action.csv"):
    ca = pd.read_csv(studies_dir / "composite_action.csv")
    k_lo, k_hi = cfg["studies"]["composite_action"]["physical_range"]
    plain, phys = ca[ca["bed_longitudinal_stiffness"] == 0], ca[ca["physical"]]
    full = ca.loc[ca["bed_longitudinal_stiffness"].idxmax()]
    holds = ca[ca["f1_diff"] >= 0]["bed_longitudinal_stiffness"]
    moved = {k: phys[f"{k}_rel"].abs().max() for k in ("bridge_defl_max", "bridge_acc80_max",
                                                        "rail_acc80_max", "force_std")}
    display(Markdown(
        f"**Composite rail action** (`studies/composite_action.csv`). The paper's "
        f"COMBIN14 rail beds act vertically only, so model A can carry the F-rail's mass but "
        f"none of its stiffness: f1(A) - f1(B) = {1e3 * plain['f1_diff'].iloc[0]:+.1f} mHz, and "
        "the paper's *A ≥ B* is out of reach. Real fastenings also hold the rail along the track "
        f"(a track resistance of {k_lo:.3g}-{k_hi:.3g} N/m per bed, "
        "EN 1991-2 6.5.4.4 / UIC 774-3, literature-unverified). With that longitudinal spring at "
        f"the rail axis, {cfg['track']['rail_height']:g} m above the girder axis, the rail acts "
        f"partly compositely: f1(A) - f1(B) = {1e3 * phys['f1_diff'].min():+.1f} to "
        f"{1e3 * phys['f1_diff'].max():+.1f} mHz over the physical range and "
        f"{1e3 * full['f1_diff']:+.1f} mHz at {full['bed_longitudinal_stiffness']:.3g} N/m "
        f"(nearly fully composite). A ≥ B holds at every stiffness tested from "
        f"{holds.min():.3g} N/m up"
        + (", so it follows at every physical value" if len(holds) and holds.min() <= k_lo
           else "") + f"; f1(A) itself rises to {phys['f1'].min():.3f}-{phys['f1'].max():.3f} Hz "
        f"(paper {REPORTED['f1_model_A']['value']:g} Hz), to which the inferred girder inertia "
        "was fitted with uz-only beds. "
        + "Over the physical range the change of the runs' rows from uz-only beds is at most "
        + ", ".join(f"{100 * v:.1f} % ({w})" for w, v in zip(
            ("bridge deflection", "bridge 80 Hz", "F-rail 80 Hz", "force std"), moved.values(),
            strict=True))
        + f"; the local band does not move (lowest local mode {phys['local_min_hz'].min():.1f}-"
        f"{phys['local_min_hz'].max():.1f} Hz against {plain['local_min_hz'].iloc[0]:.1f}), and "
        f"the rail's axial modes enter from {phys['axial_min_hz'].min():.1f} Hz. The default "
        "keeps the paper's uz-only beds; `track.bed_longitudinal_stiffness` switches it on."))
    figure("study_composite_action")

# %% [markdown]
# ## Paper vs reproduced

# %% tags=["remove-input"]
shown = comparison.fillna({"unit": ""}).copy()
LOAD = placeholders.loader(RES)  # the reasons' numbers, from this folder's results
shown["why it differs"] = [
    placeholders.fill(differences[i]["reason"], LOAD, uq=have("uq/bands.csv"))
    if i in differences else "" for i in shown["id"]]
for col in ("rel_error", "rel_error_identified"):
    shown[col] = shown[col].map(lambda x: "" if pd.isna(x) else f"{100 * x:+.1f} %")
if have("uq/bands.csv"):  # the band columns come from the UQ's own file
    band = pd.read_csv(bands_path)
    flags = band.groupby("id")[["band_flag", "band_flag_identified"]].agg(
        lambda f: "".join(f.fillna(""))).reindex(shown["id"]).fillna("")
    shown["band vs status"] = [" / ".join(f for f in (f"default: {a}" if a else "",
                                                      f"identified: {b}" if b else "") if f)
                               for a, b in flags.values]
    band_columns = []
    for sc, rows in band.groupby("scenario"):
        rows = rows.set_index("id").reindex(shown["id"])
        band_columns.append(f"5-95 % band, {sc}")
        shown[band_columns[-1]] = [
            "" if pd.isna(lo) else f"{lo:.4g} - {hi:.4g}" + (" (contains paper)" if inside
                                                              else " (excludes paper)")
            for lo, hi, inside in zip(rows["p05"], rows["p95"], rows["inside"], strict=True)]
else:  # the quick paper (rule paper_quick) or a config without a UQ: no band column
    band_columns = []
    display(Markdown("*This paper was built without the UQ: the 5-95 % bands over the unknowns "
                     "are in the full paper (`paper/paper.html`).*"))
shown = shown[["id", "quantity", "unit", "paper", "tolerance", "reproduced", "rel_error",
               "status", "identified", "rel_error_identified", "status_identified",
               *(band_columns + ["band vs status"] if band_columns else []),
               "why it differs"]]


def colour(row):
    tint = {"match": "#e8f5e9", "differs": "#fdecea"}
    return f"background-color: {tint[row['status_identified']]}"


table(shown, "Paper against reproduced: every value the paper reports, on the default and the "
      "identified sets, with the paper-derived tolerance and, where a row differs, why "
      "(`paper/comparison.csv`); rows tinted by the identified set's status.",
      colour=colour, uuid="comparison",  # id T_comparison: test_paper_browser.py
      styles=[{"selector": "td:last-child", "props": "min-width: 22em"}])


# %% [markdown]
# ## Reproducibility
#
# `make reproduce` rebuilds everything here from the configuration; `make test` also checks each
# row above against its tolerance. Figures: `figures/`, tables: `tables/`,
# metrics: `metrics/`, the comparison: `paper/comparison.csv`.
