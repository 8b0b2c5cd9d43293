"""The co-simulation master: scenarios, FMU slaves, stepping loop, observers, analysis, CLI."""
