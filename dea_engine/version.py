"""The engine's version, in a module of its own so that any module can read it without
importing the package (which imports them all)."""

__version__ = "0.1.0"
