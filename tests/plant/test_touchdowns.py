"""Every contact seen (issue 26): the plant reports the first touchdown's speed, the worst and the
count, so a bounce's soft second contact cannot hide a hard first one. A lift-off under 1 cm
(thrust near the weight chattering on the skids) is the same contact; one above it is a new one."""
from __future__ import annotations

import math

import pytest

from hexsil.sil.airframe.geometry import hover_rpm
from hexsil.sil.plant.kernel import HOP_M
from tests.support.helpers import airborne

G = 9.8


def bounce(airframe, drop_m: float, lift: float, lift_s: float):
    """Dropped from drop_m with the motors off; on the ground, `lift` x hover thrust for lift_s
    (it lifts off, or does not), then the motors off again: down it comes."""
    p = airborne(airframe, 0.0, alt=drop_m, world="ideal")
    p.advance(round(math.sqrt(2 * drop_m / G) + 0.3, 1))
    first = p.truth()
    w = hover_rpm(airframe) * math.sqrt(lift)
    top = 0.0                                   # the highest it gets after the first contact
    p.set_rpm([w] * 6)
    for i in range(round(2.0 / 0.005) + round(lift_s / 0.005)):
        if i == round(lift_s / 0.005):
            p.set_rpm([0.0] * 6)
        p.advance(0.005)
        top = max(top, p.truth().altitude)
    return first, top, p.truth()


def test_a_bounce_keeps_the_first_and_the_worst_contact(airframe):
    first, top, tr = bounce(airframe, 0.1, lift=1.3, lift_s=0.5)      # 1.4 m/s, then up and down from higher
    v1 = first.touchdown_speed
    assert v1 == pytest.approx(math.sqrt(2 * G * 0.1), rel=0.02) and first.touchdowns == 1
    assert top > 0.2                                                   # it really lifted off
    assert tr.touchdowns == 2 and tr.on_ground and not tr.crashed
    assert tr.first_touchdown_speed == v1                              # the first, kept
    assert tr.touchdown_speed > v1                                     # the second fell from higher
    assert tr.worst_touchdown_speed == max(v1, tr.touchdown_speed)


def test_a_soft_second_contact_does_not_hide_a_hard_first(airframe):
    first, top, tr = bounce(airframe, 0.12, lift=1.2, lift_s=0.25)     # 1.5 m/s, a short hop, a slow return
    assert top > HOP_M and tr.touchdowns == 2
    assert tr.first_touchdown_speed == first.touchdown_speed == pytest.approx(math.sqrt(2 * G * 0.12), rel=0.02)
    assert tr.touchdown_speed < 0.5 * tr.first_touchdown_speed         # the last is the soft one...
    assert tr.worst_touchdown_speed == tr.first_touchdown_speed        # ...the worst is not


def test_a_hop_under_a_centimetre_is_the_same_contact(airframe):
    first, top, tr = bounce(airframe, 0.05, lift=1.1, lift_s=0.3)
    assert 0.002 < top < HOP_M                                         # off the skids, under a centimetre
    assert tr.touchdown_speed > 0.2                                    # and down again
    assert tr.touchdowns == 1 and tr.first_touchdown_speed == first.touchdown_speed


def test_no_contact_reads_zero(airframe):
    p = airborne(airframe, 0.0, alt=20.0, world="ideal")
    p.advance(0.5)
    tr = p.truth()
    assert (tr.touchdowns, tr.first_touchdown_speed, tr.worst_touchdown_speed) == (0, 0.0, 0.0)
