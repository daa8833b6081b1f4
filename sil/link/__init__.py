"""The radio link: the XBee S2C model in simulated time (xbee.py), the firmware UART's real
rate and a receiver's tolerance of a mismatch (uart_rate.py), and the ground-side dongle's
hosts (dongle.py): a pty (pty_port.py) and UDP peers (udp_port.py), merged at MAVLink frame
boundaries (frames.py)."""
from .dongle import GroundDongle
from .pty_port import PortError, PtyPort
from .udp_port import UdpPort, parse_host_port
from .xbee import LinkConfig, XBeeLink

__all__ = ["GroundDongle", "LinkConfig", "XBeeLink", "PortError", "PtyPort", "UdpPort", "parse_host_port"]
