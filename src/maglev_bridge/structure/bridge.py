"""FE mesh of the twin box-girder bridge, with (model A) or without (model B) the F-rail track.

Geometry (model-reference §3.2): x along the span, y across, z up. Two girder lines at
y = -s/2 (track 0) and y = +s/2 (track 1), s = track spacing, meshed at ``girder_dx``;
transverse diaphragms at the config's x positions, meshed at ``diaphragm_dx``; in model A
one merged F-rail line per track over ``rail_x`` at ``rail_dx``, tied to the coincident girder
node by a uz-only spring (COMBIN14, with an optional dashpot in parallel: rail-pad damping) at
every rail bed. With the default config: 382 elements in B and 744 in A, as the paper reports.
With ``rail_ends: continuous`` the F-rail runs on ``approach_length`` beyond both ends of
``rail_x``, its beds off the span on rigid ground (fixed nodes), as guideways are laid, so the
free rail ends lie on the approaches, not on the span.

Restraints: the girders are simply supported with torsional bearings (uz, uy, rx held at
both ends, ux at x = 0), as §10 of the model reference requires. The study is vertical, so the
F-rail line keeps only (uz, ry); with ``restrain_in_plane`` the girders and diaphragms keep only
the out-of-plane grillage DOFs (uz, rx, ry) as well. Every member lies in the plane z = 0 with
symmetric sections, so in-plane and out-of-plane motions decouple exactly: the restraint removes
the lateral and axial modes and changes no vertical mode.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .assembly import Mesh
from .elements import Section

MODELS = ("A", "B")
IN_PLANE = [0, 1, 5]  # ux, uy, rz


def _grid(start: float, stop: float, dx: float, what: str) -> np.ndarray:
    n = round((stop - start) / dx)
    if n < 1 or abs(n * dx - (stop - start)) > 1e-9:
        raise ValueError(f"{what}: length {stop - start} m is not a multiple of {dx} m")
    return np.linspace(start, stop, n + 1)


def _index_of(x_grid: np.ndarray, x: float, what: str) -> int:
    i = int(np.argmin(np.abs(x_grid - x)))
    if abs(x_grid[i] - x) > 1e-9:
        raise ValueError(f"{what} at x = {x} m does not fall on a girder node")
    return i


def girder_section(bridge: dict[str, Any], extra_mass: float = 0.0) -> Section:
    """Equivalent box-girder section; ``extra_mass`` [kg/m] is non-structural dead load."""
    g, E = bridge["girder"], bridge["E"]
    mass = g["mass"]
    return Section(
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
    )


def rectangle_torsion_constant(a: float, b: float) -> float:
    """St Venant J of an a x b rectangle (a >= b), Roark's series approximation [m^4]."""
    a, b = max(a, b), min(a, b)
    return a * b**3 * (1 / 3 - 0.21 * (b / a) * (1 - (b / a) ** 4 / 12))


def diaphragm_section(bridge: dict[str, Any]) -> Section:
    """Rectangular diaphragm plate: ``thickness`` along x, ``depth`` vertical."""
    d, E = bridge["diaphragm"], bridge["E"]
    t, h, rho = d["thickness"], d["depth"], d["density"]
    A, Iy, Iz = t * h, t * h**3 / 12, h * t**3 / 12
    return Section(
        E=E,
        G=E / (2 * (1 + bridge["nu"])),
        A=A,
        Iy=Iy,
        Iz=Iz,
        J=rectangle_torsion_constant(t, h),
        As_y=5 / 6 * A,
        As_z=5 / 6 * A,
        mass=rho * A,
        rotary_y=rho * Iy,
        rotary_z=rho * Iz,
        polar=rho * (Iy + Iz),
    )


def rail_section(track: dict[str, Any]) -> Section:
    """One merged F-rail line per track: two rails' section, the whole track-panel mass."""
    E, rho = track["E_steel"], track["density_steel"]
    A = 2 * track["A_rail_each"]
    Iy = 2 * track["I_rail_each"]
    return Section(
        E=E,
        G=E / (2 * (1 + track["nu_steel"])),
        A=A,
        Iy=Iy,
        Iz=Iy,
        J=Iy,
        As_y=5 / 6 * A,
        As_z=5 / 6 * A,
        mass=track["m_track"],
        rotary_y=rho * Iy,
        rotary_z=rho * Iy,
        polar=2 * rho * Iy,
    )


def _on_grid(x: float, dx: float) -> bool:
    return abs(x / dx - round(x / dx)) < 1e-9


def geometry_problems(
    bridge: dict[str, Any], track: dict[str, Any], model: str
) -> list[tuple[str, str, str]]:
    """(section, key, problem) of every span-dependent position that does not fit the
    structure, found before any mesh is built: the diaphragms must lie on the span, on girder
    nodes, with one on each bearing (ref §3.2: six at 5 m on 25 m); in model A the F-rail
    (free ends) must lie on the span, leave less than two rail-bed spacings bare at either end,
    and every rail bed must fall on a girder node and an F-rail node."""
    span, dx = bridge["span"], bridge["mesh"]["girder_dx"]
    out = []
    if not _on_grid(span, dx):
        out.append(("bridge", "span", f"{span} m is not a multiple of mesh.girder_dx = {dx} m"))
    xd = sorted(bridge["diaphragm"]["x"])
    off = [x for x in xd if x < -1e-9 or x > span + 1e-9 or not _on_grid(x, dx)]
    if off:
        out.append(("bridge", "diaphragm.x", f"{off} m: not on a girder node of the {span} m span"))
    if not xd or abs(xd[0]) > 1e-9 or abs(xd[-1] - span) > 1e-9:
        out.append(
            (
                "bridge",
                "diaphragm.x",
                f"{xd} m: needs a diaphragm on each bearing, at 0 and at the span {span} m "
                "(bridge.span)",
            )
        )
    if model != "A":
        return out
    (x0, x1), s, rdx = track["rail_x"], track["support_spacing"], track["rail_dx"]
    if not 0 <= x0 < x1 <= span:
        return [
            *out,
            ("track", "rail_x", f"[{x0}, {x1}] m does not lie on the {span} m span (bridge.span)"),
        ]
    bare = max(x0, span - x1)
    if bare >= 2 * s:
        out.append(
            (
                "track",
                "rail_x",
                f"[{x0}, {x1}] m leaves {bare:g} m of the {span} m span (bridge.span) without "
                f"F-rail at one end, two rail-bed spacings ({2 * s:g} m) or more: set "
                "track.rail_x for this span",
            )
        )
    if not _on_grid(x1 - x0, s):
        out.append(("track", "rail_x", f"length {x1 - x0:g} m is not a multiple of {s} m"))
    if not (_on_grid(x0, dx) and _on_grid(s, dx)):
        out.append(
            ("track", "support_spacing", f"rail beds at {x0} + k {s} m miss the {dx} m girder mesh")
        )
    if not _on_grid(s, rdx):
        out.append(("track", "rail_dx", f"{rdx} m does not divide the bed spacing {s} m"))
    return out


def build_mesh(bridge: dict[str, Any], track: dict[str, Any], model: str) -> Mesh:
    """Mesh of model ``A`` (train-track-bridge) or ``B`` (train-bridge) from config sections."""
    if model not in MODELS:
        raise ValueError(f"model must be one of {MODELS}, got {model!r}")
    span, spacing = bridge["span"], bridge["track_spacing"]
    x_g = _grid(0.0, span, bridge["mesh"]["girder_dx"], "girder")
    y_lines = np.array([-spacing / 2, spacing / 2])
    up = np.array([0.0, 0.0, 1.0])

    nodes: list[np.ndarray] = []
    beams: list[tuple[int, int, int, int]] = []  # (n1, n2, section, group)
    node_sets: dict[str, np.ndarray] = {}

    def add_nodes(xyz: np.ndarray) -> np.ndarray:
        start = sum(len(n) for n in nodes)
        nodes.append(xyz)
        return np.arange(start, start + len(xyz))

    def add_line(idx: np.ndarray, section: int, group: int) -> None:
        beams.extend((a, b, section, group) for a, b in zip(idx[:-1], idx[1:], strict=True))

    extra = bridge["model_B_extra_dead_load"] if model == "B" else 0.0
    sections = [girder_section(bridge, extra), diaphragm_section(bridge)]
    groups = ["girder", "diaphragm"]
    for k, y in enumerate(y_lines):
        idx = add_nodes(np.column_stack([x_g, np.full_like(x_g, y), np.zeros_like(x_g)]))
        node_sets[f"girder_{k}"] = idx
        add_line(idx, 0, 0)

    y_d = _grid(y_lines[0], y_lines[1], bridge["mesh"]["diaphragm_dx"], "diaphragm")
    diaphragm_nodes = []
    for xd in bridge["diaphragm"]["x"]:
        i = _index_of(x_g, xd, "diaphragm")
        inner = add_nodes(np.column_stack([np.full(len(y_d) - 2, xd), y_d[1:-1], 0 * y_d[1:-1]]))
        diaphragm_nodes.append(inner)
        line = np.r_[node_sets["girder_0"][i], inner, node_sets["girder_1"][i]]
        add_line(line, 1, 1)
    node_sets["diaphragm"] = np.concatenate(diaphragm_nodes) if diaphragm_nodes else np.zeros(0)

    springs: list[tuple[int, int]] = []
    if model == "A":
        sections.append(rail_section(track))
        groups.append("rail")
        x0, x1 = track["rail_x"]
        if track.get("rail_ends", "free") == "continuous":  # on over rigid approach beds
            x0, x1 = x0 - track["approach_length"], x1 + track["approach_length"]
        x_r = _grid(x0, x1, track["rail_dx"], "F-rail")
        x_s = _grid(x0, x1, track["support_spacing"], "F-rail supports")
        on_span = (x_s >= -1e-9) & (x_s <= span + 1e-9)
        ground = add_nodes(np.column_stack([x_s[~on_span], np.zeros((int((~on_span).sum()), 2))]))
        node_sets["ground"] = ground
        for k, y in enumerate(y_lines):
            z = np.full_like(x_r, track["rail_height"])
            idx = add_nodes(np.column_stack([x_r, np.full_like(x_r, y), z]))
            node_sets[f"rail_{k}"] = idx
            add_line(idx, 2, 2)
            bed = iter(ground)
            for xs, girder_bed in zip(x_s, on_span, strict=True):
                ir = int(np.argmin(np.abs(x_r - xs)))
                if abs(x_r[ir] - xs) > 1e-9:
                    raise ValueError(f"rail bed at x = {xs} m does not fall on an F-rail node")
                below = (
                    node_sets[f"girder_{k}"][_index_of(x_g, xs, "rail bed")]
                    if girder_bed
                    else next(bed)
                )
                springs.append((idx[ir], below))

    xyz = np.vstack(nodes)
    b = np.array(beams, dtype=int)
    mesh = Mesh(
        nodes=xyz,
        beams=b[:, :2],
        beam_section=b[:, 2],
        beam_up=np.tile(up, (len(b), 1)),
        beam_group=b[:, 3],
        sections=sections,
        group_names=groups,
        springs=np.array(springs, dtype=int).reshape(-1, 2),
        spring_k=np.full(len(springs), track["k_support"] if springs else 0.0),
        spring_c=np.full(len(springs), track.get("fastener_damping", 0.0) if springs else 0.0),
        node_sets=node_sets,
    )
    _apply_restraints(mesh, bridge)
    return mesh


def _apply_restraints(mesh: Mesh, bridge: dict[str, Any]) -> None:
    fixed = mesh.fixed
    for k in (0, 1):
        line = mesh.node_sets[f"girder_{k}"]
        for end in (line[0], line[-1]):
            fixed[end, [1, 2]] = True  # uy, uz: simple support
            if bridge["supports"]["torsion_restrained"]:
                fixed[end, 3] = True  # rx: torsional bearing
        fixed[line[0], 0] = True  # ux: fixed bearing at x = 0
    if bridge["restrain_in_plane"]:
        structure = np.r_[mesh.node_sets["girder_0"], mesh.node_sets["girder_1"]]
        fixed[np.r_[structure, mesh.node_sets["diaphragm"]].astype(int)[:, None], IN_PLANE] = True
    fixed[mesh.node_sets.get("ground", np.zeros(0, int))] = True  # rigid approach beds
    for name, idx in mesh.node_sets.items():
        if name.startswith("rail_"):
            fixed[idx[:, None], [0, 1, 3, 5]] = True  # F-rail keeps uz and ry only
