"""External modal bases (``pipeline.modal_files``, docs/modal-basis.md): our model-A basis out
to CSV and UFF and back in drives the same coupled run, and a basis the run cannot use is
refused with the reason."""

import copy

import numpy as np
import pandas as pd
import pytest

from conftest import cli
from maglev_bridge.interaction.runner import run_case
from maglev_bridge.pipeline import modal_files as mf

CASE = {"model": "A", "speed_kmh": 100.0}
CHANNELS = ("bridge_disp", "bridge_acc", "rail_disp", "rail_acc", "force", "gap", "q")


@pytest.fixture(scope="module")
def untruncated(sections):
    """Run sections without the static correction, which an imported basis cannot carry."""
    out = copy.deepcopy(sections)
    out["modal"]["truncation"] = "none"
    return out


@pytest.fixture(scope="module")
def reference(bases, untruncated):
    return run_case(bases["A"], CASE, untruncated, "A_100")[0]


def peak_relative(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.abs(b - a)) / np.max(np.abs(a - a.mean())))


def test_a_basis_through_csv_drives_the_same_run(tmp_path, bases, untruncated, reference):
    """17 significant digits: the imported arrays are our own, and the run equal to 1e-10
    (measured: 0, bit for bit)."""
    mf.write_csv(tmp_path / "A", bases["A"])
    back = mf.read(tmp_path / "A")
    for key in ("freq", "phi_girder_uz", "phi_girder_ry", "phi_rail_uz", "phi_rail_ry",
                "spring_delta", "x_girder", "x_rail", "y_lines", "output_x", "length"):  # fmt: skip
        assert np.array_equal(back[key], bases["A"][key]), key
    run = run_case(back, CASE, untruncated, "A_100_csv")[0]
    for key in CHANNELS:
        assert peak_relative(reference[key], run[key]) <= 1e-10, key


def test_a_basis_through_uff_drives_the_run_to_its_six_digits(
    tmp_path, bases, untruncated, reference
):
    """UFF 55 stores 6 significant digits (E13.5), so the target of 1e-10 is out of the
    format's reach: every shape value comes back within 5e-6 of itself (half a unit in its
    sixth digit), and the run within 2e-4 of each
    channel's peak fluctuation (measured 8.7e-5 on the F-rail acceleration, 7e-6 on the force:
    rounding of 66 modes adds up in the 80 Hz content)."""
    mf.write_uff(tmp_path / "A.uff", bases["A"])
    b = bases["A"]
    back = mf.read(tmp_path / "A.uff", {"line": 0, "x": float(b["output_x"])}, float(b["length"]))
    assert np.allclose(back["freq"], b["freq"], rtol=5e-6, atol=0)
    assert np.array_equal(back["kind"], b["kind"])  # in the 55 datasets' id lines
    assert np.array_equal(back["wavelength"], b["wavelength"], equal_nan=True)
    for key in ("phi_girder_uz", "phi_girder_ry", "phi_rail_uz", "phi_rail_ry"):
        assert np.all(np.abs(back[key] - b[key]) <= 5.0001e-6 * np.abs(b[key])), key
    run = run_case(back, CASE, untruncated, "A_100_uff")[0]
    for key in CHANNELS[:-1]:
        assert peak_relative(reference[key], run[key]) <= 2e-4, key


def _bundle(tmp_path, basis):
    folder = tmp_path / "bad"
    mf.write_csv(folder, basis)
    return folder


@pytest.mark.parametrize(
    "table, change, says",
    [
        ("nodes.csv", lambda t: t[~((t["line"] == "girder") & (t["track"] == 0))],
         "no girder line 0"),
        ("nodes.csv", lambda t: t.rename(columns={"x [m]": "x [mm]"}),
         "column 'x' is in 'mm', expected 'm'"),
        ("shapes.csv", lambda t: t.rename(columns={"uz [m/kg^0.5]": "uz [m]"}),
         "column 'uz' is in 'm', expected 'm/kg^0.5'"),
        ("modes.csv", lambda t: t.assign(**{"modal_mass [kg]": 2.0}),
         "mode 1 has a modal mass of 2 kg, not 1: the shapes must be mass-normalised"),
        ("modes.csv", lambda t: t.assign(**{"freq [Hz]": t["freq [Hz]"][::-1].to_numpy()}),
         "frequencies must be positive and ascending"),
        ("shapes.csv", lambda t: t.iloc[:-1], "a node has no shape value for every mode"),
        ("springs.csv", lambda t: t.assign(lower=99999), "spring node(s) [99999]"),
        ("shapes.csv", lambda t: t.assign(**{"uz [m/kg^0.5]": t["uz [m/kg^0.5]"].where(
            t.index != 7, np.nan)}), "shapes.csv: column 'uz': row 8 holds nan, not a finite"),
        ("modes.csv", lambda t: t.assign(**{"freq [Hz]": t["freq [Hz]"].where(
            t.index != 2, np.inf)}), "modes.csv: column 'freq': row 3 holds inf"),
        ("nodes.csv", lambda t: t.astype({"x [m]": object}).assign(**{"x [m]": ["x0"] + list(
            t["x [m]"].iloc[1:])}), "nodes.csv: column 'x': row 1 holds 'x0', not a finite"),
        ("modes.csv", lambda t: t.assign(mode=t["mode"].where(t.index != 4, 99)),
         "modes must be numbered 1..66 once each (missing [5]"),
        ("modes.csv", lambda t: t.iloc[:0], "modes.csv: no rows"),
        ("nodes.csv", lambda t: t.assign(**{"x [m]": 1000 * t["x [m]"]}),
         "the girder lines span 25000 (x 0 to 25000), but the length the train crosses is 25 m"),
    ],
)  # fmt: skip
def test_a_basis_the_run_cannot_use_is_refused_with_the_reason(
    tmp_path, bases, table, change, says
):
    folder = _bundle(tmp_path, bases["A"])
    path = folder / table
    change(pd.read_csv(path)).to_csv(path, index=False)
    with pytest.raises(mf.BasisFileError, match=None) as e:
        mf.read(folder)
    assert says in str(e.value)


@pytest.mark.parametrize(
    "name, damage, says",
    [
        ("nodes.csv", b"\xff\xfe\x00x", "nodes.csv: not a UTF-8 CSV table"),
        ("basis.yaml", b"output: {line: 0, x: [\n", "basis.yaml: not YAML"),
        ("basis.yaml", b"- 1\n- 2\n", "basis.yaml: not a mapping"),
    ],
)
def test_a_file_of_a_csv_basis_that_is_not_its_format_is_refused_naming_it(
    tmp_path, bases, name, damage, says
):
    folder = _bundle(tmp_path, bases["A"])
    (folder / name).write_bytes(damage)
    with pytest.raises(mf.BasisFileError) as e:
        mf.read(folder)
    assert says in str(e.value)


@pytest.mark.parametrize("cut", [0.5, 0.999])
def test_a_truncated_uff_file_is_refused(tmp_path, bases, cut):
    """Cut inside a mode's dataset (half of the file, or its last line missing): refused, not
    read as a basis of fewer modes."""
    path = tmp_path / "A.uff"
    mf.write_uff(path, bases["A"])
    lines = path.read_text().splitlines(keepends=True)
    path.write_text("".join(lines[: int(cut * len(lines))]))
    with pytest.raises(mf.BasisFileError, match=r"A\.uff: truncated: it ends inside a dataset"):
        mf.read(path, {"line": 0, "x": 12.5}, 25.0)


def test_a_uff_basis_in_millimetres_is_refused(tmp_path, bases):
    path = tmp_path / "A.uff"
    mf.write_uff(path, bases["A"])
    text = path.read_text().splitlines()
    i = next(k for k, line in enumerate(text) if line.split() == ["164"])
    text[i + 2] = text[i + 2].replace("1.0000000000000000D+00", "1.0000000000000000D+03", 1)
    path.write_text("\n".join(text) + "\n")  # dataset 164: 1000 file length units per metre
    with pytest.raises(mf.BasisFileError, match="length unit of 0.001 m"):
        mf.read(path)


@pytest.mark.parametrize("truncation", ["static", "augmented"])
def test_an_imported_basis_refuses_the_static_correction(tmp_path, bases, sections, truncation):
    """It has no static flexibility (that needs the stiffness and mass matrices):
    modal.truncation static or augmented is refused naming the key, not run without the
    correction."""
    mf.write_csv(tmp_path / "A", bases["A"])
    modal = {"truncation": truncation, "augmented_f_max": 400.0}
    with pytest.raises(ValueError, match=f"modal.truncation: {truncation} needs"):
        run_case(mf.read(tmp_path / "A"), CASE, sections | {"modal": modal}, "A_100_csv")


def _imported_config(tmp_path, basis_path, truncation="none", own=""):
    """An overlay with model A_ext on ``basis_path`` (``own``: its entry's extra keys) and
    ``modal.truncation``, which the structure models follow."""
    overlay = tmp_path / "imported.yaml"
    overlay.write_text(
        f"modal: {{truncation: {truncation}}}\n"
        "models:\n"
        f"  A_ext: {{basis: {basis_path}, output: {{line: 0, x: 12.5}}, length: 25.0, "
        f"track: f_rail{own}}}\n"
        "cases:\n"
        "  A_ext_100: {model: A_ext, speed_kmh: 100.0}\n"
    )
    return overlay


def test_a_model_entry_naming_an_imported_basis_runs_like_the_model_it_came_from(tmp_path, bases):
    """models.A_ext.basis names model A's basis exported to CSV: `maglev-bridge run A_ext_100`
    gives the histories of A_100 on the same config (truncation none), bit for bit."""
    from maglev_bridge.pipeline import io

    mf.write_csv(tmp_path / "A_basis", bases["A"])
    overlay = _imported_config(tmp_path, tmp_path / "A_basis")
    for case in ("A_ext_100", "A_100"):
        done = cli("run", case, "--config", str(overlay), "--out", str(tmp_path / f"{case}.npz"))
        assert done.returncode == 0, done.stderr[-2000:]
    ours, _ = io.load_npz(tmp_path / "A_100.npz")
    imported, meta = io.load_npz(tmp_path / "A_ext_100.npz")
    assert all(np.array_equal(ours[k], imported[k]) for k in ours)
    assert meta["model"] == "A_ext"


@pytest.mark.parametrize(
    "entry, says",
    [
        ("{basis: nowhere, output: {line: 0, x: 12.5}, length: 25.0, track: f_rail}",
         "config key 'models.A_ext.basis': 'nowhere' does not exist"),
        ("{basis: BASIS, track: f_rail}",
         "config key 'models.A_ext': an imported basis needs ['output', 'length']"),
        ("{structure: twin_box_25, basis: BASIS, track: f_rail}",
         "['basis'] belong to an imported basis, not to a structure entry"),
        ("{track: f_rail}", "needs 'structure' (an entry of structures) or 'basis' (a file)"),
    ],
)  # fmt: skip
def test_a_bad_imported_model_entry_is_refused_naming_its_key(tmp_path, bases, entry, says):

    mf.write_csv(tmp_path / "A_basis", bases["A"])
    overlay = tmp_path / "bad.yaml"
    overlay.write_text(f"models:\n  A_ext: {entry.replace('BASIS', str(tmp_path / 'A_basis'))}\n")
    done = cli("list", "--config", str(overlay))
    assert done.returncode == 2 and says in done.stderr, done.stderr[-2000:]


def test_the_static_correction_on_an_imported_basis_is_refused_before_any_job(tmp_path, bases):
    """Set on the imported model's entry; and on a structure model's entry, where
    modal.truncation governs."""
    mf.write_csv(tmp_path / "A_basis", bases["A"])
    overlay = _imported_config(tmp_path, tmp_path / "A_basis", own=", truncation: static")
    done = cli("run", "A_ext_100", "--config", str(overlay))
    assert done.returncode == 2
    assert "config key 'models.A_ext.truncation': static needs the static flexibility" in (
        done.stderr
    )
    (tmp_path / "own.yaml").write_text("models: {A: {truncation: none}}\n")
    done = cli("list", "--config", str(tmp_path / "own.yaml"))
    assert done.returncode == 2 and "['truncation'] belong to an imported basis" in done.stderr


def test_an_imported_basis_keeps_its_own_truncation_beside_the_default(tmp_path, bases):
    """modal.truncation stays augmented for the structure models; the imported model runs with
    none (recorded in its run's meta), and the structure model A with the augmentation."""
    from maglev_bridge.pipeline import io

    mf.write_csv(tmp_path / "A_basis", bases["A"])
    overlay = _imported_config(tmp_path, tmp_path / "A_basis", truncation="augmented")
    for case, expected in (("A_ext_100", "none"), ("A_100", "augmented")):
        out = tmp_path / f"{case}.npz"
        done = cli("run", case, "--config", str(overlay), "--out", str(out))
        assert done.returncode == 0, done.stderr[-2000:]
        assert io.load_npz(out)[1]["truncation"] == expected


def test_an_edited_imported_basis_reruns_its_modes(tmp_path, bases):
    """The basis files are inputs of rule modal: a run makes A_ext.npz (in its config file's
    folder, results/runs/imported/), an edited modes.csv schedules that job again (and what
    follows), an untouched one nothing."""
    from conftest import scratch, snakemake_in

    work = scratch(tmp_path / "work")
    mf.write_csv(work / "A_basis", bases["A"])
    overlay = _imported_config(work, "A_basis")
    args = ["results/runs/imported/modal/A_ext.npz", "--configfile", str(overlay)]
    done = snakemake_in(work, *args)
    assert done.returncode == 0, done.stderr[-3000:]
    planned = snakemake_in(work, "-n", *args)
    assert "Nothing to be done" in planned.stdout + planned.stderr
    modes = work / "A_basis" / "modes.csv"
    table = pd.read_csv(modes)
    table.loc[0, "freq [Hz]"] *= 1.01
    table.to_csv(modes, index=False, float_format="%.17g")
    planned = snakemake_in(work, "-n", *args)
    assert "Modal extraction of model A_ext" in planned.stdout
    assert "(changed: input A_basis/modes.csv)" in planned.stderr


@pytest.mark.parametrize(
    "track, drop_springs, says",
    [
        ("none", False, "config key 'models.A_ext.track': 'none', but"),
        ("f_rail", True, "an F-rail basis needs its fastener springs"),
    ],
)
def test_a_track_option_the_file_contradicts_is_refused(tmp_path, bases, track, drop_springs, says):
    """Rule modal's reading of an imported basis (``modal.variant_basis``): a model declared
    without the F-rail on a file with rail lines, and an F-rail file without fastener springs
    (the rail-pad dashpots need them), are refused with the reason."""
    from maglev_bridge.pipeline.modal import variant_basis

    mf.write_csv(tmp_path / "A", bases["A"])
    if drop_springs:
        (tmp_path / "A" / "springs.csv").unlink()
    entry = {"basis": str(tmp_path / "A"), "output": {"line": 0, "x": 12.5}, "length": 25.0,
             "track": track}  # fmt: skip
    with pytest.raises(mf.BasisFileError) as e:
        variant_basis({"model": entry}, {"f_max": 150.0, "local_energy_share": 0.5}, "A_ext")
    assert says in str(e.value)


def test_an_imported_basis_outside_the_cut_off_is_refused_or_its_end_logged(
    tmp_path, bases, caplog
):
    """``modal.f_max`` below the file's first mode leaves no mode: refused naming the key and
    the file's lowest frequency (it was an IndexError); a file ending below ``f_max`` runs on
    what it has, with a warning and the highest mode in the basis' meta."""
    from maglev_bridge.pipeline.modal import variant_basis

    mf.write_csv(tmp_path / "A", bases["A"])
    entry = {"basis": str(tmp_path / "A"), "output": {"line": 0, "x": 12.5}, "length": 25.0,
             "track": "f_rail"}  # fmt: skip
    first, top = float(bases["A"]["freq"][0]), float(bases["A"]["freq"][-1])
    with pytest.raises(mf.BasisFileError) as e:
        variant_basis({"model": entry}, {"f_max": 0.5 * first, "local_energy_share": 0.5}, "X")
    assert f"config key 'modal.f_max': {0.5 * first:g} Hz is below the lowest mode" in str(e.value)
    assert f"({first:.2f} Hz)" in str(e.value)
    with caplog.at_level("WARNING", logger="maglev_bridge"):
        basis, meta = variant_basis({"model": entry}, {"f_max": 2 * top, "local_energy_share": 0.5},
                                    "X")  # fmt: skip
    assert meta["highest_mode_hz"] == pytest.approx(top, rel=1e-15)
    assert len(basis["freq"]) == len(bases["A"]["freq"])
    assert f"ends at {top:.2f} Hz, below modal.f_max = {2 * top:g} Hz" in caplog.text
    caplog.clear()
    with caplog.at_level("WARNING", logger="maglev_bridge"):  # at the ends: kept, no warning
        lowest, _ = variant_basis({"model": entry}, {"f_max": first, "local_energy_share": 0.5},
                                  "X")  # fmt: skip
        whole, _ = variant_basis({"model": entry}, {"f_max": top, "local_energy_share": 0.5}, "X")
    assert len(lowest["freq"]) == 1 and len(whole["freq"]) == len(bases["A"]["freq"])
    assert "ends at" not in caplog.text


def test_export_basis_names_the_file_after_the_model(tmp_path, config):
    """``export-basis`` of a basis made by rule modal's stage: results/export/A_basis.uff
    (the basis' meta names its variant; it held the model's entry, a dict, before)."""
    from conftest import cli
    from maglev_bridge.pipeline.cases import expand, modal_sections
    from maglev_bridge.pipeline.io import load_npz
    from maglev_bridge.pipeline.modal import modal_stage

    variants, _ = expand(config)
    modal = {k: config["modal"][k] for k in ("f_max", "local_energy_share")}
    npz = tmp_path / "A.npz"
    modal_stage(modal_sections(config, variants, "A"), modal, "A", npz, tmp_path / "A.csv")
    assert load_npz(npz)[1]["model"] == "A"
    done = cli("export-basis", str(npz), "--format", "uff", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "results/export/A_basis.uff").is_file()
    assert "modes of model A from" in done.stdout
