"""Firmware figures: AVR flash and RAM (avr-size), and the host cost of one control step."""
import subprocess
import sys
from pathlib import Path

FW = Path(__file__).resolve().parents[1] / "firmware"


def main() -> int:
    subprocess.run(["make", "-s", "-C", str(FW), "avr"], check=True, capture_output=True)
    print("avr:", (FW / "build" / "avr" / "budget.txt").read_text().strip(),
          "(flash = .text + .data, static RAM = .data + .bss; budgets 32768 / 2048)")
    out = subprocess.run(["make", "-s", "-C", str(FW), "bench"], check=True, capture_output=True, text=True)
    print(out.stdout.strip())
    # simavr stops the benchmark itself once it has printed; timeout guards a hang
    avr = subprocess.run(["timeout", "60", "make", "-s", "-C", str(FW), "avr-bench"], capture_output=True, text=True)
    print(avr.stdout.strip() or "avr control step: simavr not available (" + avr.stderr.strip()[-200:] + ")")
    return 0


if __name__ == "__main__":
    sys.exit(main())
