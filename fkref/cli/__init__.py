"""The ``fkref`` command line (`fkref.cli.main`): it turns argv into calls of the library and
their results into exit statuses; one module per command."""
