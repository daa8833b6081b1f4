"""Open-loop flights of the plant alone (no firmware): schedules of pulses or rpm (schedule.py),
flown and recorded (fly.py, trajectory.py); `hexsil fly` replays the paper's sec. 5.1."""
from .fly import PAPER_COMPAT_MASS_KG, fly_schedule, fly_with_paper_compat
from .schedule import BUILTIN, ScheduleError, load_schedule

__all__ = ["PAPER_COMPAT_MASS_KG", "fly_schedule", "fly_with_paper_compat", "BUILTIN", "ScheduleError", "load_schedule"]
