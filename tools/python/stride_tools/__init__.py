"""Stride's Python tools: stride-sweep and stride-tune, which run stride-sim and stride-gait
many times on a Dask cluster (docs/sweeps.md)."""

# The project's version (CMakeLists.txt project()); the ctest python_tools checks they agree.
__version__ = "0.1.0"
