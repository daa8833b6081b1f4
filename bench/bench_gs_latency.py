"""Keypress to PWM, hop by hop, at 9600 and 57600 baud.

1. The ground station (wall clock, measured): a key event posted to the running app (run_test)
   until its MANUAL_CONTROL frame is on the serial port: the port is one end of a pty this
   benchmark reads, with the time of each byte. Twice: an idle link, and with ~60 messages/s
   of telemetry coming in (as from the craft). 20 presses each; median and worst.
2. The XBee link (simulated, sil/link/xbee.py): the frame on the ground UART, the radio's
   packetisation timeout (RO character times), RF latency and air time, the air radio's UART
   into the AT90CAN128. Each figure is the link model's own arithmetic, checked against its Hop
   fed the same frame.
3. The board (simulated): keypress sent to the pulse widths changing, from bench_sil's
   latency_ms (the whole SIL: link, firmware, PWM), minus the link: the read at the first
   control tick after the stop bit and the width going out from the next PWM frame.
The goal: the ground station adds at most one control tick (2.5 ms) to the link's floor."""
from __future__ import annotations

import asyncio
import os
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from textual import events  # noqa: E402

from bench_sil import latency_ms  # noqa: E402
from hexsil.groundstation.app import GroundStation  # noqa: E402
from hexsil.groundstation.config import GsConfig  # noqa: E402
from hexsil.protocol import keys as K  # noqa: E402
from hexsil.protocol.mav import Decoder, Encoder, mavlink  # noqa: E402
from hexsil.sil.link.xbee import AIR_BITRATE, LinkConfig, XBeeLink  # noqa: E402

TICK_MS = 2.5            # the firmware's 400 Hz control tick
TRIALS = 20


class PortEnd:
    """The far end of the ground station's port: times each MANUAL_CONTROL that moves forward,
    and (optionally) writes telemetry into it."""

    def __init__(self, telemetry: bool) -> None:
        self.master, self.slave = os.openpty()
        self.path = os.ttyname(self.slave)
        self.forward: list[float] = []
        self._stop = threading.Event()
        self._threads = [threading.Thread(target=self._read, daemon=True)]
        if telemetry:
            self._threads.append(threading.Thread(target=self._write, daemon=True))
        for t in self._threads:
            t.start()

    def _read(self) -> None:
        dec = Decoder()
        while not self._stop.is_set():
            try:
                data = os.read(self.master, 4096)
            except OSError:
                return
            now = time.perf_counter()
            for m in dec.feed(data):
                if m.get_type() == "MANUAL_CONTROL" and m.x > 0:
                    self.forward.append(now)

    def _write(self) -> None:
        enc = Encoder(1, 1)
        att = mavlink.MAVLink_attitude_message(0, 0, 0, 0, 0, 0, 0)
        hb = mavlink.MAVLink_heartbeat_message(2, 0, 0, 0, 3, 3)
        k = 0
        while not self._stop.is_set():
            os.write(self.master, enc.pack(hb if k % 60 == 0 else att))
            k += 1
            time.sleep(1 / 60)

    def close(self) -> None:
        self._stop.set()
        os.close(self.master)
        os.close(self.slave)


async def gs_hop_ms(telemetry: bool) -> tuple[list[float], list[float]]:
    """(key event -> bytes on the port, key event -> RadioLink.press called) per press, ms."""
    end = PortEnd(telemetry)
    out, ui = [], []
    try:
        with tempfile.TemporaryDirectory() as tmp:
            app = GroundStation(GsConfig(port=end.path, truth_port=None, tlog=Path(tmp) / "l.tlog"))
            pressed = []
            press = app.link.press
            app.link.press = lambda code: (pressed.append(time.perf_counter()), press(code))[1]
            async with app.run_test(size=(80, 24)) as pilot:
                await pilot.pause(1.0)
                for _ in range(TRIALS):
                    n = len(end.forward)
                    t0 = time.perf_counter()
                    app.post_message(events.Key("5", "5"))
                    while len(end.forward) == n and time.perf_counter() - t0 < 2:
                        await asyncio.sleep(0.0005)
                    out.append((end.forward[n] - t0) * 1e3)
                    ui.append((pressed[-1] - t0) * 1e3)
                    await pilot.pause(app.cfg.key_hold_s + 0.3)     # released: the next press is new
    finally:
        end.close()
    return out, ui


def link_hops_ms(baud: int) -> tuple[dict[str, float], float]:
    """The link model's hops for one MANUAL_CONTROL frame, and the Hop's own delivery time."""
    frame = Encoder().pack(K.manual_control({5}))
    cfg = LinkConfig(baud=baud)
    n, bt = len(frame), cfg.byte_ns / 1e6
    hops = {f"ground UART ({n} B at {baud})": n * bt,
            f"packetisation (RO {cfg.ro_chars} chars)": cfg.ro_chars * bt,
            f"RF latency + air time ({AIR_BITRATE // 1000} kb/s)": cfg.latency_ms + n * 8 * 1e3 / AIR_BITRATE,
            "air UART into the AT90CAN128": n * bt}
    up = XBeeLink(cfg).up
    up.push(frame, 0)
    got, t = b"", 0
    while len(got) < n:
        t += 10_000                                   # 10 us steps
        got += up.pop_due(t)
    return hops, t / 1e6


def main() -> int:
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    runs = {tele: asyncio.run(gs_hop_ms(tele)) for tele in (False, True)}
    gs = {tele: r[0] for tele, r in runs.items()}
    for tele, (v, ui) in runs.items():
        what = "with 60 msg/s of telemetry coming in" if tele else "idle link"
        print(f"ground station, key event -> MANUAL_CONTROL on the port ({what}): median "
              f"{statistics.median(v):.1f} ms, worst {max(v):.1f} ms; of which key event -> RadioLink.press: "
              f"median {statistics.median(ui):.2f} ms, worst {max(ui):.2f} ms ({TRIALS} presses; one control "
              f"tick is {TICK_MS} ms)")
    for baud in (9600, 57600):
        hops, model = link_hops_ms(baud)
        floor = sum(hops.values())
        lo, med, hi = latency_ms(baud)
        print(f"\n{baud} baud, keypress sent -> PWM (simulated): median {med:.1f} ms (min {lo:.1f}, max {hi:.1f})")
        for name, ms in hops.items():
            print(f"  {name:<45s} {ms:6.2f} ms")
        print(f"  {'= the link (the Hop model: ' + format(model, '.2f') + ' ms)':<45s} {floor:6.2f} ms")
        print(f"  {'board: next tick, next PWM frame (median)':<45s} {med - floor:6.2f} ms")
        g = statistics.median(gs[True])
        print(f"  {'+ the ground station (median, telemetry on)':<45s} {g:6.2f} ms  -> {med + g:.1f} ms key to PWM")
    return 0


if __name__ == "__main__":
    sys.exit(main())
