"""The ``ahcc`` command line: the parser and ``main`` (``main``), stream commands (``stream``), tools
(``tools``) and training commands (``train``)."""
