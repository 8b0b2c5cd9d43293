"""Guidance: conflict detection, grazing avoidance, multi-target resolution, tracker and gain design.

Pure numerics on numpy/scipy/control: no I/O, no fmpy.
"""
