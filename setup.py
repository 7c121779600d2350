"""Package layout for setuptools: the user's top-level folders become package data.

The application lives in app/s25d (import name s25d), the built-in effects in plugins/,
and shaders/, formats/ and samples/ are installed inside the s25d package so that they
are found through importlib.resources from any install, editable or not.
"""
import tempfile

from setuptools import find_packages, setup

# Build and metadata folders of this run's own, outside the source tree: two installs of one
# checkout at the same time (CI and an editor's, two worktrees' venvs) then never share a
# build/ or s25d.egg-info/ folder that the other is writing.
scratch = tempfile.mkdtemp(prefix="s25d-build-")

app_packages = find_packages("app")
plugin_packages = find_packages("plugins")
data_packages = {"s25d.shaders": "shaders", "s25d.formats": "formats", "s25d.samples": "samples"}

package_dir = {pkg: "app/" + pkg.replace(".", "/") for pkg in app_packages}
package_dir.update({pkg: "plugins/" + pkg.replace(".", "/") for pkg in plugin_packages})
package_dir.update(data_packages)

setup(
    packages=app_packages + plugin_packages + list(data_packages),
    package_dir=package_dir,
    package_data={
        "s25d.shaders": ["**/*.vert", "**/*.tesc", "**/*.tese", "**/*.geom", "**/*.frag", "**/*.glsl", "**/*.comp"],
        "s25d.formats": ["*.json", "conformance/**/*"],
        "s25d.samples": ["*.s25d", "*.py", "assets/*", "svg/*", "plugin_template/*.tmpl", "plugin_template/**/*.tmpl"],
        "s25d_effects": ["*.glsl", "**/*.glsl", "*.png", "**/*.png", "*.json"],
        "s25d": ["py.typed"],
    },
    include_package_data=False,
    options={"build": {"build_base": f"{scratch}/build"}, "egg_info": {"egg_base": scratch}},
)
