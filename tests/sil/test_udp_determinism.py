"""A UDP peer is an external input like the pty: what it sends is taken at the SIL's next look
at its ports, in simulated time, so the same input at the same simulated time flies the same
flight, bit for bit (real sockets, the in-process firmware, no pacing)."""
import socket

from hexsil.protocol import keys as K
from hexsil.protocol.mav import Decoder, Encoder
from hexsil.sil.runner import Sim, SimConfig


def fly(seed: int = 3):
    peer = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    peer.bind(("127.0.0.1", 0))
    peer.settimeout(10.0)
    cfg = SimConfig.of(board="paper", mount="free",
                       backend="inproc", pacing=0.0, seed=seed, udp_out=[f"127.0.0.1:{peer.getsockname()[1]}"])
    down = bytearray()
    try:
        with Sim(cfg) as sim:
            sim.run(0.5)
            data, sil_addr = peer.recvfrom(65535)            # the SIL's address, from its first datagram
            down += data
            peer.sendto(Encoder().pack(K.arm_command(True)), sil_addr)     # while the SIL stands still
            sim.run(3.0)
            peer.settimeout(0.0)
            try:
                while True:
                    down += peer.recv(65535)
            except BlockingIOError:
                pass
            return sim.truth_state(), sim.last_reply.pulse_us, bytes(down), sim.ground.uplink_frames
    finally:
        peer.close()


def test_the_same_udp_input_at_the_same_simulated_time_flies_the_same_flight():
    a, b = fly(), fly()
    truth_a, pulses_a, down_a, frames_a = a
    assert (truth_a.position_ned, truth_a.quaternion, truth_a.rpm) == (b[0].position_ned, b[0].quaternion, b[0].rpm)
    assert pulses_a == b[1] and down_a == b[2]                           # the downlink, byte for byte
    assert frames_a == [0, 1]                                            # no pty; one frame from the peer
    msgs = Decoder().feed(down_a)
    acks = [m for m in msgs if m.get_type() == "COMMAND_ACK"]
    # it crossed the radio and took effect: IN_PROGRESS, then ACCEPTED once the level calibration passed
    assert [(m.command, m.result) for m in acks] == [(400, 5), (400, 0)]
    armed = [bool(m.base_mode & 128) for m in msgs if m.get_type() == "HEARTBEAT"]
    assert armed[0] is False and armed[-1] is True
