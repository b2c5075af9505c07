"""Errors, line-marked safe YAML, declarative schema checks, key names and shared math: what every layer uses."""
