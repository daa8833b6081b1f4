"""Rotor geometry -> positions, spin signs and the mixing (allocation) matrix.

Frames are MAVLink's: body FRD, so a rotor at azimuth psi (clockwise from forward, seen
from above) sits at r = l (cos psi, sin psi, 0). Thrust acts along -z_body, so rotor i gives
    tau_x = -y_i c_T w_i^2      (right-side rotor faster -> roll left, negative)
    tau_y = +x_i c_T w_i^2      (front rotor faster -> nose up, positive)
    tau_z = -s_i c_Q w_i^2      (reaction torque; s_i = +1 for a rotor spinning CW seen from above)
Mapping to the paper's Eq. (16), which is written in a Z-up frame: our tau_x row is the
negative of the paper's first row, our tau_y and tau_z rows equal the paper's second and third.
"""
from __future__ import annotations

import math

import numpy as np

from hexsil.sil.airframe import Airframe


def spin_signs(af: Airframe) -> np.ndarray:
    """+1 where the rotor spins CW seen from above (angular velocity along +z_body, down)."""
    return np.array([1.0 if r.spin == "cw" else -1.0 for r in af.rotors])


def rotor_positions(af: Airframe) -> np.ndarray:
    """6x3 rotor hub positions in the body FRD frame, metres."""
    l = af.frame.arm_length_m
    az = [math.radians(r.azimuth_deg) for r in af.rotors]
    return np.array([[l * math.cos(a), l * math.sin(a), 0.0] for a in az])


def mixing_matrix(af: Airframe) -> np.ndarray:
    """4x6 matrix A with [T, tau_x, tau_y, tau_z] = A @ (rpm^2). Derived from geometry alone."""
    ct = af.rotor.thrust_coeff_N_per_rpm2
    cq = af.rotor.torque_coeff_Nm_per_rpm2
    pos = rotor_positions(af)
    spin = spin_signs(af)
    return np.vstack([
        np.full(6, ct),
        -pos[:, 1] * ct,
        pos[:, 0] * ct,
        -spin * cq,
    ])


PAPER_TO_FRD = np.diag([1.0, -1.0, 1.0, 1.0])
"""Maps the paper's [T, tau_x, tau_y, tau_z] (Eqs. 16, 21) to ours: only tau_x changes sign."""


def hover_rpm(af: Airframe) -> float:
    """Rotor speed at which six equal rotors carry the weight: c_T 6 w^2 = m g."""
    return math.sqrt(af.body.mass_kg * af.body.gravity_mps2 / (6.0 * af.rotor.thrust_coeff_N_per_rpm2))
