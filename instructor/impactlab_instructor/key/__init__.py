"""The answer key, one module per chapter."""
