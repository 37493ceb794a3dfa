"""spanmorph_runner: fly the span-morphing scenarios of the closed-loop SSP and report them.

The SSP (`dist/SpanMorphClosedLoop.ssp`) is the single description of the system: its components,
connections and one parameter set per scenario. The runner drives the three FMUs through fmpy's
FMI 2.0 co-simulation calls (fmpy ignores SSD parameter bindings, so the set is applied here), with
the same fixed-step exchange as libcosim and ecos, and writes per run a CSV, figures and a
JSON summary.
"""

__all__ = ["__version__"]
__version__ = "0.1.0"
