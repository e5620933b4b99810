"""firmware_sim: a MAVLink flight-controller simulator that behaves like ArduCopter in GUIDED mode, with a simulated
ground vehicle (sysid 17, like ArduPilot SITL's ship), so landguide's bridge is tested without an autopilot.

Run `python -m firmware_sim --help`. It talks to the bridge only over MAVLink, never by import.
"""
