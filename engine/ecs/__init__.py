"""The running app: esper world, components and resources, the built-in systems, plugins and hot reload."""
