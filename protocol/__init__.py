"""hexsil's radio protocol: the MAVLink 2 dialect (hexsil.xml), the nine commands (keys.toml),
and the lockstep protocol between plant and firmware (lockstep.md)."""
