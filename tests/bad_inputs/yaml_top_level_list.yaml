# Bad input: a list where the scenario mapping should be.
- ownship
- simulation
