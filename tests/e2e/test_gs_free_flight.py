"""The ground station's flight on the default board (issue 30): `hexsil sim` with no board,
mount or world given (what `./dev run` flies: the gyro board, free flight, the realistic world),
flown from the Textual app under run_test through the pty, as a person flies it from the keys:
9 unlocks, 7 held climbs, released the height holds, 5 held tilts it forward, released it
levels, 8 held lands it, 9 locks it. Every figure is read from what the station shows and hears
(the truth channel for the true state, the telemetry for what the craft says of itself).

The figures are the issue's goals where an end-to-end flight can measure them (upright hands
off, level within about a second of a released tilt, a touchdown at the landing speed, one
contact), with the sampling's margin; the goals over seeds with the faults on are the SIL's
tests'."""
import math
import threading
import time

from hexsil.groundstation.link import RadioLink
from hexsil.groundstation.state import euler_from_quat
from hexsil.groundstation.widgets.panels import LinkPanel, StatusPanel
from hexsil.protocol.params import BY_NAME
from tests.e2e.test_groundstation import (FIRST_CONTACT_S, HOLD_WALL_S, KEYS_HELD_S, PACING, SimHold, gs_for, text,
                                          wait_for)
from tests.support.sil_process import SilProcess

CLIMB_RATE = BY_NAME["PILOT_SPEED_UP"].default / 100      # m/s while 7 is held (1.0)
ANGLE_MAX = BY_NAME["ANGLE_MAX"].default / 100            # deg: what a held tilt key asks for (10)
LAND_SPEED = BY_NAME["LAND_SPEED"].default / 100          # m/s: the descent near the ground (0.4)
CLIMB_S, TILT_S, LAND_MAX_S = 5.0, 2.0, 40.0              # simulated seconds the keys are held (8: at most)
UNLOCK_WALL_S = 60.0      # the unlock's checks (the sensors up, the gyro calibrated, the estimate settled)
UPRIGHT_DEG = 3.0         # hands off, climbing or holding: the craft stays level (today's board tipped to 31 deg)


def sample(s) -> dict:
    """What the station's link has in a snapshot: the true state (its truth channel) and the
    craft's own word; angles in degrees, the tilt from level (body z against the vertical)."""
    t = s.truth
    roll, pitch, _ = euler_from_quat(t.q)
    tilt = math.degrees(math.acos(max(-1.0, min(1.0, math.cos(roll) * math.cos(pitch)))))
    return dict(t=t.time_usec / 1e6, x=t.x, alt=-t.z, climb=-t.vz, pitch=math.degrees(pitch), tilt=tilt,
                on_ground=bool(t.on_ground), pitch_est=math.degrees(s.pitch), landed=s.landed, armed=s.armed,
                phase=s.phase, crash=s.crash)


class Recorder:
    """The station's view sampled every 5 ms of wall time by a thread of its own, each truth
    sample once (the UI's event loop may be busy: a press can take a second, SimHold's note)."""

    def __init__(self, link) -> None:
        self.link, self.samples, self._stop = link, [], threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.is_set():
            s = RadioLink.snapshot(self.link)          # (RadioLink's: PilotLink's belongs to the UI thread)
            if s.truth is not None and (not self.samples or s.truth.time_usec / 1e6 > self.samples[-1]["t"]):
                self.samples.append(sample(s))
            time.sleep(0.005)

    def now(self) -> float:
        return self.samples[-1]["t"] if self.samples else 0.0

    async def until(self, pilot, t_end: float) -> None:
        assert await wait_for(pilot, lambda: self.now() >= t_end, timeout=HOLD_WALL_S, step=0.02), \
            f"the SIL's time never reached {t_end:.2f} s (at {self.now():.2f} s)"

    def window(self, t0: float, t1: float) -> list:
        return [x for x in self.samples if t0 <= x["t"] <= t1]

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=5)


def denials(app) -> int:
    return sum(e[3].startswith("ACK 400: DENIED") for e in app.link.snapshot().log)


async def unlock(pilot, app) -> None:
    """9 as a pilot presses it: once the station shows the IMU ok, and again after a refusal (the
    craft says why in a STATUSTEXT: its sensors still coming up, its checks not passed yet), until
    standby (the ESCs armed, idle)."""
    assert await wait_for(pilot, lambda: "IMU ok" in text(app, StatusPanel), timeout=30), text(app, StatusPanel)
    end = time.monotonic() + UNLOCK_WALL_S
    while time.monotonic() < end:
        before = denials(app)
        await pilot.press("9")
        await wait_for(pilot, lambda: "STANDBY" in text(app, StatusPanel) or denials(app) > before,
                       timeout=max(1.0, end - time.monotonic()))
        if "STANDBY" in text(app, StatusPanel):
            return
        await pilot.pause(1.0)
    raise AssertionError(f"no standby in {UNLOCK_WALL_S:g} s:\n{text(app, LinkPanel)}")


async def test_the_default_board_unlocks_climbs_tilts_lands_and_locks_from_the_keys(tmp_path):
    sil = SilProcess(tmp_path, "--backend", "process", pacing=PACING, listen_truth=False)   # nothing else: the default
    rec = None
    try:
        banner = "".join(sil.banner)
        assert "board gyro, mount free" in banner and "world realistic: " in banner, banner
        app = gs_for(sil, tmp_path, key_hold_s=KEYS_HELD_S)
        climb = SimHold(app.link, 7, CLIMB_S)
        tilt = SimHold(app.link, 5, TILT_S)
        land = SimHold(app.link, 8, LAND_MAX_S, until=lambda s: s.landed and s.truth.on_ground)
        async with app.run_test(size=(150, 45)) as pilot:
            assert await wait_for(pilot, lambda: "connected" in text(app, LinkPanel) and "LOCKED" in text(app, StatusPanel)
                                  and "board gyro" in text(app, StatusPanel), timeout=FIRST_CONTACT_S), \
                text(app, StatusPanel)
            rec = Recorder(app.link)

            # 9: unlock; standby, on the ground, level
            await unlock(pilot, app)
            s0 = rec.samples[-1]
            assert s0["on_ground"] and s0["alt"] < 0.05 and s0["tilt"] < 2.0, s0

            # 7 held: it takes off and climbs at the rate asked, upright
            await pilot.press("7")
            await climb.wait(pilot)
            up = rec.window(climb.start, climb.released)
            assert max(x["tilt"] for x in up) <= UPRIGHT_DEG, max(up, key=lambda x: x["tilt"])
            top = up[-1]
            assert 0.6 * CLIMB_RATE * CLIMB_S <= top["alt"] <= 1.8 * CLIMB_RATE * CLIMB_S + 1.5, top   # (5 m asked)
            last2 = rec.window(climb.released - 2.0, climb.released)
            rate = (last2[-1]["alt"] - last2[0]["alt"]) / (last2[-1]["t"] - last2[0]["t"])
            assert 0.7 * CLIMB_RATE <= rate <= 1.4 * CLIMB_RATE, (rate, last2[0], last2[-1])
            assert await wait_for(pilot, lambda: "FLYING" in text(app, StatusPanel))

            # released: the height holds, hands off, upright
            await rec.until(pilot, climb.released + 5.0)
            hover = rec.window(climb.released + 1.5, climb.released + 5.0)
            assert len(hover) > 10, hover
            assert max(x["alt"] for x in hover) - min(x["alt"] for x in hover) <= 1.0, hover
            assert max(abs(x["climb"]) for x in hover) <= 0.3, hover
            assert max(x["tilt"] for x in hover) <= UPRIGHT_DEG, max(hover, key=lambda x: x["tilt"])
            held_alt, x0 = hover[-1]["alt"], hover[-1]["x"]

            # 5 held: nose down, forward (+x), the tilt bounded by ANGLE_MAX; the station sees it
            await pilot.press("5")
            await tilt.wait(pilot)
            tilted = rec.window(tilt.start, tilt.released)
            nose = min(x["pitch"] for x in tilted)
            assert -(ANGLE_MAX + 3.0) <= nose <= -0.5 * ANGLE_MAX, nose
            assert min(x["pitch_est"] for x in tilted) <= -0.5 * ANGLE_MAX, [x["pitch_est"] for x in tilted]
            assert all(abs(x["alt"] - held_alt) <= 1.5 for x in tilted), (held_alt, tilted)

            # released: level again within about a second, with no more than a small overshoot
            await rec.until(pilot, tilt.released + 4.0)
            after = rec.window(tilt.released, tilt.released + 4.0)
            assert max(x["pitch"] for x in after) <= 3.0, max(after, key=lambda x: x["pitch"])   # the overshoot
            level = rec.window(tilt.released + 1.5, tilt.released + 4.0)
            assert max(x["tilt"] for x in level) <= UPRIGHT_DEG, max(level, key=lambda x: x["tilt"])
            assert after[-1]["x"] - x0 >= 0.3, (x0, after[-1])                   # it went forward
            assert all(abs(x["alt"] - held_alt) <= 1.5 for x in after), (held_alt, after)

            # 8 held until it has landed: down at the landing speed, one contact, upright, no crash
            await pilot.press("8")
            await land.wait(pilot)
            assert land.released < land.start + LAND_MAX_S, f"not landed after {LAND_MAX_S:g} s of 8 held"
            await rec.until(pilot, land.released + 3.0)
            down = rec.window(land.start, land.released + 3.0)
            first = next(i for i, x in enumerate(down) if x["on_ground"])
            near = [x for x in down[:first] if x["alt"] <= 0.5]
            assert near and max(-x["climb"] for x in near) <= LAND_SPEED + 0.2, near       # the touchdown (0.4 m/s)
            assert all(x["on_ground"] for x in down[first:]), "it left the ground again"   # one contact
            end = down[-1]
            assert end["landed"] and end["tilt"] <= 5.0 and end["crash"] == 0 and end["armed"], end
            assert not any(x["crash"] for x in rec.samples), next(x for x in rec.samples if x["crash"])

            # 9: locked (on the ground: sent at once), the motors stopped
            await pilot.press("9")
            assert await wait_for(pilot, lambda: not app.link.snapshot().armed, timeout=20), text(app, LinkPanel)
            assert await wait_for(pilot, lambda: "LOCKED" in text(app, StatusPanel)
                                  and "UNLOCKED" not in text(app, StatusPanel), timeout=10)
            assert await wait_for(pilot, lambda: max(app.link.snapshot().pulse_us) <= 1000, timeout=10), \
                app.link.snapshot().pulse_us
    finally:
        if rec is not None:
            rec.stop()
        sil.stop()
