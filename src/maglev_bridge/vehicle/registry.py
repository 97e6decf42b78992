"""Vehicles as config entries: the types of ``vehicles.<name>.type`` and what each builds.

A coupled run reads its vehicle from its sections (``pipeline.cases.case_sections``): the
entry's ``type`` under ``vehicle`` and, by type,

* ``ems_modules``: levitation modules on air springs with gap-controlled electromagnets
  (``train.build_train``, ``control.build_controller``) from the sections ``train``,
  ``electromagnet`` and ``controller`` (``SECTIONS``: the config's, the entry's overrides
  merged by ``pipeline.cases.vehicle_sections``); with ``levitation: passive`` the same train
  with each force point's closed loop replaced by its linearisation at rest, a passive
  spring-dashpot (``passive_levitation``);
* ``sprung_mass``: passive rigid bodies (``count`` at ``spacing``) on spring-dampers whose
  lower ends ride on the structure (Yang & Yau 1997): one contact, or two at
  +-axle_spacing / 2 with a pitch inertia, each directly or through an unsprung mass on a
  contact spring (``sprung_mass``, ``contact.SpringContact``); its parameters are the entry's
  own;
* ``moving_force``: ``count`` equal constant forces ``force`` at ``spacing`` (Fryba's moving
  load, the closed-form limit: no vehicle dynamics; ``moving_force``, ``contact.ConstantForce``).

``build(sections)`` gives the kernel's vehicle: the module matrices (``train.Train``) and the
contact law of every point (a magnet controller or a spring-damper).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .contact import ConstantForce, SpringContact
from .control import Controller, build_controller
from .train import G_ACC, Train, build_train

EMS, SPRUNG, FORCE = "ems_modules", "sprung_mass", "moving_force"
ACTIVE, PASSIVE = "active", "passive"  # an ems_modules entry's levitation
SECTIONS = {EMS: ("train", "electromagnet", "controller"), SPRUNG: (), FORCE: ()}  # sections read
CARRIER_HZ = 1.0  # the moving forces' carrier body (``moving_force``) [Hz]
TYPES = tuple(SECTIONS)


def sprung_mass(vehicle: dict[str, Any], g: float = G_ACC) -> tuple[Train, SpringContact]:
    """``count`` (default 1) equal rigid bodies, ``spacing`` [m] apart (centre to centre), on
    springs whose lower ends ride on the structure, and their spring-damper law: one contact
    per body (DOF z, upward) or, with ``axle_spacing`` s and ``pitch_inertia`` J, two at +-s/2
    from its centre of mass (DOFs z and theta, nose-up; the front contact first, the first
    body's at the vehicle's nose), each carrying an equal share of the weight. With
    ``unsprung_mass`` m_u each contact rides through its own unsprung mass (DOF z_u<j>) on a
    contact spring ``contact_stiffness`` (dashpot ``contact_damping``, default 0), the
    suspension (``stiffness``, ``damping``) between the body and it (Yang & Yau's sprung mass
    over a wheel)."""
    mass = vehicle["mass"]
    if "axle_spacing" in vehicle:
        half = vehicle["axle_spacing"] / 2
        offsets, body = np.array([half, -half]), np.vstack([np.ones(2), [half, -half]])
        M_body, dofs = np.diag([mass, vehicle["pitch_inertia"]]), ["z", "theta"]
    else:
        half, offsets, body, M_body, dofs = (
            0.0,
            np.zeros(1),
            np.ones((1, 1)),
            np.array([[mass]]),
            ["z"],
        )
    n_c, n_b = len(offsets), len(dofs)
    weight = (mass + vehicle.get("unsprung_mass", 0.0) * n_c) * g / n_c  # per contact
    count, spacing = vehicle.get("count", 1), vehicle.get("spacing", 0.0)
    geometry = {
        "point_offsets": offsets, "module_offsets": -half - spacing * np.arange(count),
        "module_pitch": spacing if count > 1 else 2 * half, "magnet_length": 0.0,
        "static_force": weight,
    }  # fmt: skip
    if "unsprung_mass" not in vehicle:
        n = n_b
        train = Train(M=M_body, C=np.zeros((n, n)), K=np.zeros((n, n)), B=body, dofs=tuple(dofs),
                      recorded=("z", dofs[-1]), **geometry)  # fmt: skip
        return train, SpringContact(vehicle["stiffness"], vehicle["damping"], weight)
    n = n_b + n_c  # the body's DOFs, then one unsprung mass per contact
    M = np.zeros((n, n))
    M[:n_b, :n_b] = M_body
    M[n_b:, n_b:] = vehicle["unsprung_mass"] * np.eye(n_c)
    stretch = np.vstack([body, -np.eye(n_c)])  # (n, n_c): body point j minus unsprung j
    unsprung, pattern = [f"z_u{j + 1}" for j in range(n_c)], stretch @ stretch.T
    train = Train(
        M=M, C=vehicle["damping"] * pattern, K=vehicle["stiffness"] * pattern,
        B=np.vstack([np.zeros((n_b, n_c)), np.eye(n_c)]), dofs=(*dofs, *unsprung),
        recorded=("z", unsprung[0]), **geometry,
    )  # fmt: skip
    law = SpringContact(vehicle["contact_stiffness"], vehicle.get("contact_damping", 0.0), weight)
    return train, law


def passive_levitation(controller: Controller) -> SpringContact:
    """The passive idealisation of a force point's gap control: the linearised force of eqs.
    (3) and (6) at rest, df = g_c dc + g_v v_hat (``Controller.force_gains``), with the
    observer's velocity taken as the gap's rate (exact below its bandwidth) and the small
    acceleration and integral feedback dropped: a spring g_c = (2 F0 / c0)(kp c0 / i0 - 1)
    and a dashpot g_v = 2 F0 kv / i0 carrying the static force F0."""
    gains = controller.force_gains()
    return SpringContact(gains["gap"], gains["v_hat"], controller.f0)


def moving_force(entry: dict[str, Any]) -> tuple[Train, ConstantForce]:
    """``count`` (default 1) downward forces ``force`` [N], the first at the vehicle's nose,
    each ``spacing`` [m] behind the one before. The kernel moves points with a body: here a
    carrier of the forces' mass on a spring of ``CARRIER_HZ``, which the forces, constant
    (f - f0 = 0), never move; it stays at rest, and the structure sees only the loads."""
    count, force = entry.get("count", 1), entry["force"]
    spacing = entry.get("spacing", 0.0)
    half = (count - 1) * spacing / 2
    offsets = half - spacing * np.arange(count)
    mass = count * force / G_ACC
    train = Train(
        M=np.array([[mass]]), C=np.zeros((1, 1)),
        K=np.array([[mass * (2 * np.pi * CARRIER_HZ) ** 2]]), B=np.ones((1, count)),
        point_offsets=offsets, module_offsets=np.array([-half]), module_pitch=2 * half,
        magnet_length=0.0, static_force=force, dofs=("z",), recorded=("z", "z"),
    )  # fmt: skip
    return train, ConstantForce(force)


def build(sections: dict[str, Any]) -> tuple[Train, Controller | SpringContact | ConstantForce]:
    """(module matrices, contact law) of the vehicle of a run's ``sections``."""
    kind = sections["vehicle"]["type"]
    if kind == SPRUNG:
        return sprung_mass(sections["vehicle"])
    if kind == FORCE:
        return moving_force(sections["vehicle"])
    train = build_train(sections["train"])
    ctrl = build_controller(sections["electromagnet"], sections["controller"], train.static_force)
    return train, ctrl if is_magnet(sections) else passive_levitation(ctrl)


def load_model(sections: dict[str, Any]) -> str:
    """How a point loads the structure (``electromagnet.load_model``); a contact: a point."""
    return sections["electromagnet"]["load_model"] if "electromagnet" in sections else "point"


def is_magnet(sections: dict[str, Any]) -> bool:
    """The vehicle levitates on gap-controlled magnets (it has a controller and observer):
    an ``ems_modules`` entry whose levitation is not the passive idealisation."""
    vehicle = sections["vehicle"]
    return vehicle["type"] == EMS and vehicle.get("levitation", ACTIVE) == ACTIVE
