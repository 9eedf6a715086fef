# One library per file format (gv_format_NAME), each with its round-trip tests in tests/formats/.
