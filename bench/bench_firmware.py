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
    return 0


if __name__ == "__main__":
    sys.exit(main())
