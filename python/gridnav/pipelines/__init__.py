"""Pipelines: configuration and sources in, the core's batch calls, numpy arrays out."""
