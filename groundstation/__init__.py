"""hexsil's ground station: a Textual terminal UI that flies the craft over a serial port
(a real XBee dongle or the SIL's pty) with the paper's nine keys."""
