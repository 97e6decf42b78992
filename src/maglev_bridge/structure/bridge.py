"""The paper's twin box-girder bridge, with (model A) or without (model B) the F-rail track, as a
``description.Structure`` built from the config sections, and the checks of its positions.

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
both ends, ux at x = 0), as §10 of the model reference requires; ``supports.x`` moves or adds
bearings (a continuous girder over several spans). The study is vertical, so the
F-rail line keeps only (uz, ry); with ``restrain_in_plane`` the girders and diaphragms keep only
the out-of-plane grillage DOFs (uz, rx, ry) as well. Every member lies in the plane z = 0 with
symmetric sections, so in-plane and out-of-plane motions decouple exactly: the restraint removes
the lateral and axial modes and changes no vertical mode.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .assembly import Mesh
from .description import Beds, Cross, Line, Structure, Support, mesh
from .elements import Section

MODELS = ("A", "B")
WITH_TRACK = ("A",)  # the models whose structure carries the F-rail (and reads section track)


def read_sections(model: str) -> tuple[str, ...]:
    """The config sections ``describe`` reads for ``model``."""
    return ("bridge", "track") if model in WITH_TRACK else ("bridge",)


def _grid(start: float, stop: float, dx: float, what: str) -> np.ndarray:
    n = round((stop - start) / dx)
    if n < 1 or abs(n * dx - (stop - start)) > 1e-9:
        raise ValueError(f"{what}: length {stop - start} m is not a multiple of {dx} m")
    return np.linspace(start, stop, n + 1)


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


def rail_section(track: dict[str, Any]) -> Section:
    """One merged F-rail line per track: two rails' section, the whole track-panel mass."""
    A, Iy = 2 * track["A_rail_each"], 2 * track["I_rail_each"]
    E, nu, rho = track["E_steel"], track["nu_steel"], track["density_steel"]
    return solid_section(E, nu, A, Iy, Iy, Iy, track["m_track"], rho)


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
    xs = bridge["supports"].get("x", [0.0, span])
    if any(x < -1e-9 or x > span + 1e-9 or not _on_grid(x, dx) for x in xs) or xs != sorted(xs):
        out.append(
            (
                "bridge",
                "supports.x",
                f"{xs} m: bearings must be ascending girder nodes on the {span} m span",
            )
        )
    return out + (rail_problems(track, span, dx) if model == "A" else [])


def rail_problems(track: dict[str, Any], span: float, dx: float) -> list[tuple[str, str, str]]:
    """The F-rail (free ends) on the span, less than two rail-bed spacings bare at either end,
    every rail bed on a girder node (mesh ``dx``) and an F-rail node."""
    out = []
    (x0, x1), s, rdx = track["rail_x"], track["support_spacing"], track["rail_dx"]
    if not 0 <= x0 < x1 <= span:
        return [
            ("track", "rail_x", f"[{x0}, {x1}] m does not lie on the {span} m span (bridge.span)")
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


def supports(bridge: dict[str, Any], n_lines: int) -> list[Support]:
    """Bearings of every girder line at ``supports.x`` (default: both ends): uy and uz held,
    rx with torsional bearings, ux at the first (the fixed bearing)."""
    xs = bridge["supports"].get("x", [0.0, bridge["span"]])
    held = ("uy", "uz", "rx") if bridge["supports"]["torsion_restrained"] else ("uy", "uz")
    return [
        Support(k, float(x), (("ux",) if i == 0 else ()) + held)
        for k in range(n_lines)
        for i, x in enumerate(xs)
    ]


def describe(bridge: dict[str, Any], track: dict[str, Any], model: str) -> Structure:
    """The paper's bridge as a ``description.Structure``: model ``A`` (train-track-bridge) or
    ``B`` (train-bridge, the F-rail's mass lumped on the girders) from config sections."""
    if model not in MODELS:
        raise ValueError(f"model must be one of {MODELS}, got {model!r}")
    span, spacing = bridge["span"], bridge["track_spacing"]
    x_g = _grid(0.0, span, bridge["mesh"]["girder_dx"], "girder")
    y_lines = [-spacing / 2, spacing / 2]
    extra = bridge["model_B_extra_dead_load"] if model == "B" else 0.0
    girder = girder_section(bridge, extra)
    lines = [Line("girder", x_g, y, 0.0, girder) for y in y_lines]
    y_d = _grid(y_lines[0], y_lines[1], bridge["mesh"]["diaphragm_dx"], "diaphragm")[1:-1]
    dia = diaphragm_section(bridge)
    crosses = [Cross(float(x), (0, 1), y_d, dia) for x in bridge["diaphragm"]["x"]]
    beds = []
    if model in WITH_TRACK:
        x0, x1 = track["rail_x"]
        if track.get("rail_ends", "free") == "continuous":  # on over rigid approach beds
            x0, x1 = x0 - track["approach_length"], x1 + track["approach_length"]
        x_r = _grid(x0, x1, track["rail_dx"], "F-rail")
        x_s = _grid(x0, x1, track["support_spacing"], "F-rail supports")
        rail = rail_section(track)
        lines += [Line("rail", x_r, y, track["rail_height"], rail) for y in y_lines]
        k, c = track["k_support"], track.get("fastener_damping", 0.0)
        beds = [Beds(j, j, x_s, k, c) for j in range(len(y_lines))]
    planar = bridge["restrain_in_plane"]
    return Structure(lines, supports(bridge, len(y_lines)), crosses, beds, planar)


def build_mesh(bridge: dict[str, Any], track: dict[str, Any], model: str) -> Mesh:
    """FE mesh of model ``A`` or ``B`` from config sections (``describe``, then ``mesh``)."""
    return mesh(describe(bridge, track, model))
