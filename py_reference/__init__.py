"""Headless moderngl harness and NumPy reference for the god-ray passes in shaders/."""
