"""NumPy twins of shaders/lib/, one file per GLSL chunk and named as it is, written
from the formulas, not from the GLSL; the pass tests hold the two together, and
tests/test_reference_lib.py holds that every chunk has its twin here."""
