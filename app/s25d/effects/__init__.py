"""Effects: the EffectSpec plugin API, parameter validation and the material library.

The public plugin API is ``EffectSpec``, ``Param``, ``Preset`` and ``read_package_file``
(with ``s25d.plugin_host.hookimpl``).
"""
from s25d.effects.package_files import read_package_file, read_package_text
from s25d.effects.spec import EffectSpec, Param, Preset

__all__ = ["EffectSpec", "Param", "Preset", "read_package_file", "read_package_text"]
