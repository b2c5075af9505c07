"""Benchmarks that need ../shared data (run as modules: python -m benchmarks.NAME)."""
