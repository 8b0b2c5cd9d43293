"""The built-in plant: own UAV and targets as an FMI 2.0 / 3.0 co-simulation FMU built from C."""

__all__: list[str] = []
