"""Helpers that drive the spanmorph FMUs from Python: raw FMI 2.0 through ctypes, the three
co-simulation masters (fmpy, libcosimpy, ecospy), SSP parsing, the analytic actuator profile, and
subprocess isolation for masters and calls that may crash the host."""
