"""Start the Qt application and the main window."""
from __future__ import annotations

import os
import sys
import traceback
from types import TracebackType


def configure_qt_gl() -> None:
    """Ask Qt for EGL on X11 so Qt and PyOpenGL (EGL platform) share one GL binding."""
    from s25d.render.gl import platform  # noqa: F401  (sets PYOPENGL_PLATFORM)

    if os.environ.get("PYOPENGL_PLATFORM") == "egl" and sys.platform.startswith("linux"):
        os.environ.setdefault("QT_XCB_GL_INTEGRATION", "xcb_egl")
    from PyQt6.QtGui import QSurfaceFormat

    fmt = QSurfaceFormat()
    fmt.setVersion(4, 2)
    fmt.setProfile(QSurfaceFormat.OpenGLContextProfile.CoreProfile)
    fmt.setDepthBufferSize(24)
    fmt.setStencilBufferSize(8)
    fmt.setSamples(4)
    QSurfaceFormat.setDefaultFormat(fmt)


def run_editor(path: str | None = None, orientation: tuple[float, float] | None = None) -> int:
    """Open the editor window (on ``path`` if given, turned to ``orientation`` = (pitch, yaw)
    degrees if given) and run the event loop."""
    configure_qt_gl()
    from PyQt6.QtCore import QCoreApplication
    from PyQt6.QtWidgets import QApplication

    from s25d.ui.main_window import MainWindow

    app: QCoreApplication = QApplication.instance() or QApplication(sys.argv[:1])
    app.setApplicationName("s25d")
    app.setOrganizationName("s25d")
    window = MainWindow()
    sys.excepthook = error_hook(window)
    window.show()
    window.start(path)
    if orientation is not None:
        window.editor.set_orientation(*orientation)
    return app.exec()


def error_hook(window):
    """An excepthook that keeps the editor alive after a bug: autosave, one line to the user.

    Without it PyQt aborts the process on an exception in a slot or a virtual method, and the
    work since the last autosave is lost. The traceback still goes to stderr for a bug report.
    """
    from PyQt6.QtWidgets import QMessageBox

    showing = False

    def hook(kind: type[BaseException], error: BaseException, tb: TracebackType | None) -> None:
        nonlocal showing
        traceback.print_exception(kind, error, tb)
        saved = window.files.autosave()
        if showing:
            return
        showing = True
        line = (str(error).splitlines() or [""])[0]
        note = " Your work was autosaved." if saved else ""
        QMessageBox.critical(window, "s25d", f"Something went wrong: {kind.__name__}: {line}.{note} Details are on the terminal.")
        showing = False

    return hook
