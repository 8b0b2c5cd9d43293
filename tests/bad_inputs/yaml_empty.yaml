# Bad input: an empty file.
# nothing here
