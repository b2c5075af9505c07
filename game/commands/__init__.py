"""The ``mimika`` subcommands, one module each: ``add_parser(sub, common, plugins)`` declares the options and
sets ``func``, the function that runs the command with the parsed arguments."""
