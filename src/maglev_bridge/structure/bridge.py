"""Structures and models described in the config, as ``description.Structure``: the girder
lines of an entry of ``structures`` (its spans, joints, diaphragms, bearings and output point)
with the sections of ``bridge``, and, for a model whose ``track`` is ``f_rail``, the F-rail of
``track`` on every girder line; the checks of their positions.

A structure entry (``structures.<name>``, all lengths in m, x of a member measured from the
start of its span): ``girder_lines_y`` (one girder line per track, at these y), ``spans`` (the
girders in sequence, simply supported on their own bearings), ``joint_gap`` (the gap between
two girders; no element crosses it), ``girder_dx``, ``diaphragm_x`` and ``diaphragm_dx``
(transverse plates between neighbouring girder lines, on every span), ``bearings_x`` (default:
both ends of every span; inside them an overhang) and ``output`` (``span``, ``line`` and ``x``,
default the span's centre: where the bridge and F-rail responses are recorded).

A model entry (``models.<name>``): ``structure``, ``track`` (``f_rail`` or ``none``) and
``extra_dead_load`` [kg/m on each girder] (model B lumps the F-rail's mass there). On each span
the rail beds lie at ``track.bed_end_distance + k track.support_spacing`` from its start, the
last as near the same distance from its end as the spacing allows (``bed_pieces``); the F-rail
runs from the first bed of the first span to the last bed of the last, continuously over the
joints, meshed at ``track.rail_dx`` (a joint bay at the nearest whole number of elements), with
free ends, or with ``rail_ends: continuous`` on ``approach_length`` more at each end over beds
on rigid ground (fixed nodes), as guideways are laid.
The paper's bridge (derivations §3.2) is entry ``twin_box_25``: with the default config 382
elements in B and 744 in A, as the paper reports.

Restraints: every girder is simply supported with torsional bearings (uz, uy, rx held at every
bearing, ux at the first of each span), as derivations §10 requires. The study is
vertical, so the F-rail line keeps only (uz, ry); with ``bridge.restrain_in_plane`` the girders
and diaphragms keep only the out-of-plane grillage DOFs (uz, rx, ry) as well. Every member lies
in the plane z = 0 with symmetric sections, so in-plane and out-of-plane motions decouple
exactly: the restraint removes the lateral and axial modes and changes no vertical mode.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np

from .assembly import Mesh
from .description import Beds, Cross, Line, Structure, Support, mesh
from .elements import Section

F_RAIL = "f_rail"  # the track option of a model whose structure carries the F-rail
TRACK_OPTIONS = (F_RAIL, "none")


def with_track(model: dict[str, Any]) -> bool:
    """Whether a model entry carries the F-rail (and reads section ``track``)."""
    return model["track"] == F_RAIL


def imported(model: dict[str, Any]) -> bool:
    """Whether a model entry is read from an imported modal basis (``basis``) rather than
    built from a structure entry."""
    return "basis" in model


def read_sections(model: dict[str, Any]) -> tuple[str, ...]:
    """The config sections ``describe`` reads for a model entry (besides its structure)."""
    return ("bridge", "track") if with_track(model) else ("bridge",)


def _grid(start: float, stop: float, dx: float, what: str) -> np.ndarray:
    n = round((stop - start) / dx)
    if n < 1 or abs(n * dx - (stop - start)) > 1e-9:
        raise ValueError(f"{what}: length {stop - start} m is not a multiple of {dx} m")
    return np.linspace(start, stop, n + 1)


def girder_section(bridge: dict[str, Any], extra_mass: float = 0.0) -> Section:
    """Equivalent box-girder section; ``extra_mass`` [kg/m] is non-structural dead load.
    ``girder.timoshenko`` t in [0, 1] keeps that share of the shear flexibility 1 / (G A_s) and
    of the rotary inertia: 1 = the inferred Timoshenko section, 0 = Euler-Bernoulli."""
    g, E = bridge["girder"], bridge["E"]
    mass, t = g["mass"], g["timoshenko"]
    return timoshenko_share(
        Section(
            E=E,
            G=E / (2 * (1 + bridge["nu"])),
            A=g["A"],
            Iy=g["I_vertical"],
            Iz=g["I_lateral"],
            J=g["J"],
            As_y=g["shear_area_lateral"],
            As_z=g["shear_area_vertical"],
            mass=mass + extra_mass,
            rotary_y=mass * g["I_vertical"] / g["A"],
            rotary_z=mass * g["I_lateral"] / g["A"],
            polar=g["polar_mass"],
        ),
        t,
    )


def timoshenko_share(section: Section, t: float) -> Section:
    """``section`` with the share t of its shear flexibility (shear areas / t) and rotary
    inertias (x t): t = 1 unchanged, t = 0 the Euler-Bernoulli beam of the same EI and mass."""
    if t == 1.0:
        return section
    shear = (lambda a: a / t) if t > 0 else (lambda a: np.inf)
    return replace(
        section,
        As_y=shear(section.As_y),
        As_z=shear(section.As_z),
        rotary_y=t * section.rotary_y,
        rotary_z=t * section.rotary_z,
    )


def rectangle_torsion_constant(a: float, b: float) -> float:
    """St Venant J of an a x b rectangle (a >= b), Roark's series approximation [m^4]."""
    a, b = max(a, b), min(a, b)
    return a * b**3 * (1 / 3 - 0.21 * (b / a) * (1 - (b / a) ** 4 / 12))


def solid_section(
    E: float, nu: float, A: float, Iy: float, Iz: float, J: float, mass: float, rho: float
) -> Section:
    """A solid section of density ``rho`` [kg/m^3] carrying ``mass`` [kg/m]: shear areas 5/6 A,
    rotary inertias rho I, polar rho (Iy + Iz)."""
    return Section(
        E=E,
        G=E / (2 * (1 + nu)),
        A=A,
        Iy=Iy,
        Iz=Iz,
        J=J,
        As_y=5 / 6 * A,
        As_z=5 / 6 * A,
        mass=mass,
        rotary_y=rho * Iy,
        rotary_z=rho * Iz,
        polar=rho * (Iy + Iz),
    )


def diaphragm_section(bridge: dict[str, Any]) -> Section:
    """Rectangular diaphragm plate: ``thickness`` along x, ``depth`` vertical."""
    d = bridge["diaphragm"]
    t, h, rho = d["thickness"], d["depth"], d["density"]
    A, Iy, Iz = t * h, t * h**3 / 12, h * t**3 / 12
    J = rectangle_torsion_constant(t, h)
    return solid_section(bridge["E"], bridge["nu"], A, Iy, Iz, J, rho * A, rho)


RAILS_PER_TRACK = 2  # the left and right F-rails, merged into one line per track


def rail_section(track: dict[str, Any]) -> Section:
    """One merged F-rail line per track: two rails' section, the whole track-panel mass;
    ``rail_timoshenko`` as ``girder.timoshenko`` (``timoshenko_share``)."""
    A, Iy = RAILS_PER_TRACK * track["A_rail_each"], RAILS_PER_TRACK * track["I_rail_each"]
    E, nu, rho = track["E_steel"], track["nu_steel"], track["density_steel"]
    section = solid_section(E, nu, A, Iy, Iy, Iy, track["m_track"], rho)
    return timoshenko_share(section, track["rail_timoshenko"])


def _on_grid(x: float, dx: float) -> bool:
    return abs(x / dx - round(x / dx)) < 1e-9


def span_starts(structure: dict[str, Any]) -> list[float]:
    """x [m] where each span's girder begins: the spans in sequence, ``joint_gap`` apart."""
    gap = structure.get("joint_gap", 0.0)
    starts = [0.0]
    for length in structure["spans"][:-1]:
        starts.append(round(starts[-1] + length + gap, 9))
    return starts


def structure_length(structure: dict[str, Any]) -> float:
    """x [m] of the end of the last girder (the first begins at 0): the length a train crosses."""
    return span_starts(structure)[-1] + structure["spans"][-1]


def output_point(structure: dict[str, Any]) -> tuple[int, float]:
    """(girder line, x [m]) of the recorded responses: ``output`` of the entry."""
    out = structure["output"]
    k = out.get("span", 0)
    return out.get("line", 0), span_starts(structure)[k] + out.get("x", structure["spans"][k] / 2)


def _bearings(structure: dict[str, Any], length: float) -> list[float]:
    return list(structure.get("bearings_x", [0.0, length]))


def bed_pieces(structure: dict[str, Any], track: dict[str, Any]) -> list[tuple[float, float]]:
    """(first, last) rail-bed x [m] on each span: the first ``bed_end_distance`` from its start,
    then the whole number of bed spacings nearest to the same distance from its end (as nearly
    centred as the spacing allows)."""
    d, s = track["bed_end_distance"], track["support_spacing"]
    out = []
    for x0, length in zip(span_starts(structure), structure["spans"], strict=True):
        n = round((length - 2 * d) / s)
        out.append((round(x0 + d, 9), round(x0 + d + n * s, 9)))
    return out


def geometry_problems(
    structure: dict[str, Any], track: dict[str, Any] | None
) -> list[tuple[str, str]]:
    """(key, problem) of every position of a structure entry (and, with ``track``, of its
    F-rail) that does not fit, found before any mesh is built; the key is relative to the
    entry, or ``track.<key>``. Refused: a span off the girder mesh, joints without a gap, a
    diaphragm off its span or its girder nodes or missing on a bearing (derivations §3.2: six at 5 m
    on 25 m) or twice at one x, girder lines not ascending, transverse members with one girder
    line, a bearing off its span or its nodes,
    an output point off the structure, and for the F-rail a span with no rail bed on it (the
    rail would leave that girder), rail beds off the girder or F-rail nodes, or two bed
    spacings or more bare at a girder end."""
    spans, dx = structure["spans"], structure["girder_dx"]
    out = [
        ("spans", f"{L} m is not a multiple of girder_dx = {dx} m")
        for L in spans
        if not _on_grid(L, dx)
    ]
    if len(spans) > 1 and not structure.get("joint_gap", 0.0) > 0:
        out.append(
            (
                "joint_gap",
                f"{structure.get('joint_gap', 0.0)} m: {len(spans)} girders in sequence need a "
                "gap > 0 between them",
            )
        )
    xd = sorted(structure.get("diaphragm_x", []))
    ys = structure["girder_lines_y"]
    n_lines = len(ys)
    if any(b - a < 0.1 for a, b in zip(ys[:-1], ys[1:], strict=True)):
        out.append(("girder_lines_y", f"{ys} m: girder lines must ascend, at least 0.1 m apart"))
    twice = sorted({x for x in xd if xd.count(x) > 1})
    if twice:
        out.append(("diaphragm_x", f"{twice} m: more than one diaphragm at the same x"))
    if xd and n_lines < 2:
        out.append(
            (
                "diaphragm_x",
                f"{xd} m: one girder line has no transverse members (give [] or a second line)",
            )
        )
    for L in dict.fromkeys(spans):
        off = [x for x in xd if x < -1e-9 or x > L + 1e-9 or not _on_grid(x, dx)]
        if off:
            out.append(("diaphragm_x", f"{off} m: not on a girder node of the {L} m span"))
        bearings = _bearings(structure, L)
        if n_lines > 1 and not all(any(abs(x - b) < 1e-9 for x in xd) for b in bearings):
            out.append(
                (
                    "diaphragm_x",
                    f"{xd} m: needs a diaphragm on each bearing {bearings} m of the {L} m span",
                )
            )
        if (
            any(x < -1e-9 or x > L + 1e-9 or not _on_grid(x, dx) for x in bearings)
            or bearings != sorted(bearings)
            or len(bearings) < 2
        ):
            out.append(
                (
                    "bearings_x",
                    f"{bearings} m: bearings must be two or more ascending girder nodes on the "
                    f"{L} m span",
                )
            )
    o = structure["output"]
    k, line = o.get("span", 0), o.get("line", 0)
    if not 0 <= k < len(spans) or not 0 <= line < n_lines:
        out.append(
            (
                "output",
                f"span {k}, line {line}: off the structure, which has spans 0..{len(spans) - 1} "
                f"and girder lines 0..{n_lines - 1}",
            )
        )
    elif not -1e-9 <= o.get("x", spans[k] / 2) <= spans[k] + 1e-9:
        out.append(("output.x", f"{o['x']} m is off the {spans[k]} m span {k}"))
    return out + (rail_problems(structure, track) if track is not None else [])


def rail_problems(structure: dict[str, Any], track: dict[str, Any]) -> list[tuple[str, str]]:
    """The F-rail's beds on every span, on its girder and F-rail nodes, at most two bed
    spacings bare at a girder end."""
    out = []
    d, s, rdx, dx = (
        track["bed_end_distance"],
        track["support_spacing"],
        track["rail_dx"],
        structure["girder_dx"],
    )
    for L, (first, last), x0 in zip(
        structure["spans"], bed_pieces(structure, track), span_starts(structure), strict=True
    ):
        if last < first:
            out.append(
                (
                    "track.bed_end_distance",
                    f"{d} m from both ends leaves no rail bed on the {L} m span at x = {x0} m: "
                    "the F-rail would leave that girder",
                )
            )
            continue
        if d >= 2 * s:
            out.append(
                (
                    "track.bed_end_distance",
                    f"leaves {d:g} m of the {L} m span at x = {x0:g} m without F-rail at its "
                    f"start, two rail-bed spacings ({2 * s:g} m) or more",
                )
            )
        bare = x0 + L - last
        if bare < -1e-9:
            out.append(
                (
                    "track.bed_end_distance",
                    f"puts the last rail bed at {last:g} m, beyond the end of the {L} m span "
                    f"at {x0 + L:g} m: the F-rail would leave that girder",
                )
            )
        elif bare >= 2 * s:
            out.append(
                (
                    "track.bed_end_distance",
                    f"leaves {bare:g} m of the {L} m span without F-rail at its end, two rail-bed "
                    f"spacings ({2 * s:g} m) or more",
                )
            )
    if not (_on_grid(d, dx) and _on_grid(s, dx)):
        out.append(
            (
                "track.support_spacing",
                f"rail beds at {d} + k {s} m from a span's start miss the {dx} m girder mesh "
                "(girder_dx)",
            )
        )
    if not _on_grid(s, rdx):
        out.append(("track.rail_dx", f"{rdx} m does not divide the bed spacing {s} m"))
    need = approach_decay_length(track)
    if track.get("rail_ends", "free") == "continuous" and track["approach_length"] < need:
        out.append(
            (
                "track.approach_length",
                f"{track['approach_length']:g} m with rail_ends continuous: the rail on its beds "
                f"needs at least {need:.2f} m beyond the end bed to act as continuous (its "
                f"end's influence decays to {APPROACH_DECAY:g} over ln(1/{APPROACH_DECAY:g})/beta,"
                f" beta = (k/(4 EI))^(1/4) = {rail_on_bed_beta(track):.3f} 1/m)",
            )
        )
    return out


APPROACH_DECAY = 0.01  # an approach is continuous when the rail end's influence is down to 1 %


def rail_on_bed_beta(track: dict[str, Any]) -> float:
    """beta = (k / (4 EI))^(1/4) [1/m] of the F-rail (both rails' EI) on its beds smeared to
    an elastic foundation, k = k_support / support_spacing [N/m^2] (Hetenyi 1946: a beam on an
    elastic foundation; the deflection near a free end decays as exp(-beta x))."""
    k = track["k_support"] / track["support_spacing"]
    return (k / (4 * track["E_steel"] * RAILS_PER_TRACK * track["I_rail_each"])) ** 0.25


def approach_decay_length(track: dict[str, Any]) -> float:
    """The approach a continuous rail needs [m]: ln(1 / APPROACH_DECAY) / beta, where the free
    end's exp(-beta x) influence has fallen to APPROACH_DECAY (3.1 m for the default track)."""
    return math.log(1 / APPROACH_DECAY) / rail_on_bed_beta(track)


def _rail_x(structure: dict[str, Any], track: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """(F-rail node x, rail-bed x): each span's beds meshed at ``rail_dx``, joint bays at the
    nearest whole number of elements, approaches on with ``rail_ends: continuous``."""
    pieces = bed_pieces(structure, track)
    if track.get("rail_ends", "free") == "continuous":  # on over rigid approach beds
        on = track["approach_length"]
        pieces[0] = (pieces[0][0] - on, pieces[0][1])
        pieces[-1] = (pieces[-1][0], pieces[-1][1] + on)
    rail, beds = [], []
    for i, (first, last) in enumerate(pieces):
        if i:
            bay = first - pieces[i - 1][1]
            n = max(1, round(bay / track["rail_dx"]))
            rail.append(np.linspace(pieces[i - 1][1], first, n + 1)[1:-1])
        rail.append(_grid(first, last, track["rail_dx"], "F-rail"))
        beds.append(_grid(first, last, track["support_spacing"], "F-rail supports"))
    return np.concatenate(rail), np.concatenate(beds)


def line_nodes(structure: dict[str, Any], track: dict[str, Any] | None) -> tuple[int, int]:
    """(nodes of the line the magnets load: the F-rail of track 0, or girder line 0 without
    it; nodes of girder line 0), counted from the entries as the mesh places them: what sizes
    the residual flexibility matrices (``structure.residual``: 2 rows per node, uz and ry)."""
    girder = sum(round(L / structure["girder_dx"]) + 1 for L in structure["spans"])
    return (len(_rail_x(structure, track)[0]) if track is not None else girder), girder


def supports(structure: dict[str, Any], torsion_restrained: bool) -> list[Support]:
    """Bearings of every girder line on every span at ``bearings_x`` (default: both ends): uy
    and uz held, rx with torsional bearings, ux at the first of each span (its fixed bearing)."""
    held = ("uy", "uz", "rx") if torsion_restrained else ("uy", "uz")
    return [
        Support(k, x0 + float(x), (("ux",) if i == 0 else ()) + held)
        for k in range(len(structure["girder_lines_y"]))
        for x0, L in zip(span_starts(structure), structure["spans"], strict=True)
        for i, x in enumerate(_bearings(structure, L))
    ]


def describe(
    structure: dict[str, Any],
    bridge: dict[str, Any],
    track: dict[str, Any] | None = None,
    extra_dead_load: float = 0.0,
) -> Structure:
    """A structure entry as a ``description.Structure``: its girder lines with the sections of
    ``bridge`` (plus ``extra_dead_load`` [kg/m]), and the F-rail of ``track`` unless None."""
    dx, y_lines = structure["girder_dx"], structure["girder_lines_y"]
    starts = span_starts(structure)
    x_g = np.concatenate(
        [_grid(x0, x0 + L, dx, "girder") for x0, L in zip(starts, structure["spans"], strict=True)]
    )
    gap = structure.get("joint_gap", 0.0)
    joints = tuple(x0 - gap / 2 for x0 in starts[1:])
    girder = girder_section(bridge, extra_dead_load)
    lines = [Line("girder", x_g, float(y), 0.0, girder, joints) for y in y_lines]
    crosses = []
    if len(y_lines) > 1:
        dia = diaphragm_section(bridge)
        for a in range(len(y_lines) - 1):
            y_d = _grid(y_lines[a], y_lines[a + 1], structure["diaphragm_dx"], "diaphragm")[1:-1]
            crosses += [
                Cross(x0 + float(x), (a, a + 1), y_d, dia)
                for x0 in starts
                for x in structure.get("diaphragm_x", [])
            ]
    beds = []
    if track is not None:
        x_r, x_s = _rail_x(structure, track)
        rail = rail_section(track)
        lines += [Line("rail", x_r, float(y), track["rail_height"], rail) for y in y_lines]
        k, c = track["k_support"], track.get("fastener_damping", 0.0)
        k_long = track.get("bed_longitudinal_stiffness", 0.0)
        beds = [Beds(j, j, x_s, k, c, k_long) for j in range(len(y_lines))]
    planar = bridge["restrain_in_plane"]
    bearings = supports(structure, bridge["supports"]["torsion_restrained"])
    return Structure(lines, bearings, crosses, beds, planar, output_point(structure))


def model_sections(config: dict[str, Any], model: str) -> dict[str, Any]:
    """What ``build`` reads for a model of the config's ``models``: its entry, its structure
    entry, ``bridge`` and (with the F-rail) ``track``."""
    if model not in config["models"]:
        raise ValueError(
            f"model {model!r} is not an entry of models (known: {sorted(config['models'])})"
        )
    entry = config["models"][model]
    if imported(entry):  # its modes come from its file: no section shapes them
        return {"model": entry}
    return {"model": entry, "structure": config["structures"][entry["structure"]]} | {
        key: config[key] for key in read_sections(entry)
    }


def modal_inputs(sections: dict[str, Any]) -> dict[str, Any]:
    """What of ``model_sections`` shapes the modes: all of it but the Rayleigh damping and
    the fastener dashpots (they enter the coupled run, tests/physics/test_modal.py)."""
    out = dict(sections)
    if "bridge" not in out:  # an imported basis
        return out
    out["bridge"] = {k: v for k, v in out["bridge"].items() if k != "damping"}
    if "track" in out:
        out["track"] = {k: v for k, v in out["track"].items() if k != "fastener_damping"}
    return out


def build(sections: dict[str, Any]) -> Structure:
    """The ``description.Structure`` of ``model_sections``' output."""
    m = sections["model"]
    track = sections["track"] if with_track(m) else None
    return describe(sections["structure"], sections["bridge"], track, m.get("extra_dead_load", 0.0))


def build_mesh(config: dict[str, Any], model: str) -> Mesh:
    """FE mesh of a model of the config (``model_sections``, ``build``, then ``mesh``)."""
    return mesh(build(model_sections(config, model)))


def model_basis(
    config: dict[str, Any], model: str, f_max: float, local_share: float
) -> dict[str, Any]:
    """Modal basis (``modes.extract``) of a model of the config, with its output point."""
    from .modes import extract

    s = build(model_sections(config, model))
    return extract(mesh(s), f_max, local_share, s.output)
