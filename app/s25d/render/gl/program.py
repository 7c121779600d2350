"""Compile and link GLSL programs; map driver errors back to file and line.

A stage's source comes with a *source map*. The composer (render/composer.py) emits
``#line K*LINE_BASE+LINE`` directives, so the line a driver reports says both the file
(K, an index into the stage's ``files`` table) and its line; without a table,
``line_map`` maps each driver line to its (file label, line). A plain file maps to itself.
Errors read ``grid.tese:14: error: 'foo' undeclared`` followed by the driver's log.
"""
from __future__ import annotations

import ctypes
import re
from dataclasses import dataclass, field

from OpenGL import GL

from s25d.errors import ShaderCompileError

STAGES = {
    "vert": GL.GL_VERTEX_SHADER,
    "tesc": GL.GL_TESS_CONTROL_SHADER,
    "tese": GL.GL_TESS_EVALUATION_SHADER,
    "geom": GL.GL_GEOMETRY_SHADER,
    "frag": GL.GL_FRAGMENT_SHADER,
}

# Mesa: "0:14(3): error: ...", NVIDIA: "0(14) : error ...", AMD/others: "ERROR: 0:14: ..."
_LOG_LINE = re.compile(r"^(?:ERROR:\s*)?(\d+)[:(](\d+)[)]?(?:\(\d+\))?\s*:?\s*(.*)$")


LINE_BASE = 100000  # lines per file in the composer's #line numbering


@dataclass
class StageSource:
    """One stage's GLSL text and where each of its lines came from."""

    label: str
    text: str
    line_map: list[tuple[str, int]] = field(default_factory=list)
    files: list[str] = field(default_factory=list)

    def origin(self, line: int) -> tuple[str, int]:
        """The (file label, line) of a line number the driver reports (1-based)."""
        if self.files:
            index, local = divmod(line, LINE_BASE)
            if 0 <= index < len(self.files):
                return self.files[index], local
            return self.label, line
        if 1 <= line <= len(self.line_map):
            return self.line_map[line - 1]
        return self.label, line


def _log_message(raw: str) -> tuple[int, str] | None:
    """(driver line, message) of one log line, or None for a line without a location."""
    match = _LOG_LINE.match(raw.strip())
    return (int(match.group(2)), match.group(3)) if match else None


def _continuation(message: str) -> str | None:
    """The text of a line that continues the error before it, or None.

    Mesa writes an overload error's candidates as further errors at the same place whose
    text is indented (``error:    float s25d_noise(vec2)``)."""
    body = re.sub(r"^(?:error|ERROR)\s*:", "", message, count=1)
    indented = body.startswith(("  ", "\t"))  # more than the one space after "error:"
    return body.strip() if body != message and indented and body.strip() else None


def _first_error(stage: StageSource, log: str) -> str:
    """``file:line: message`` of the first error, with its continuation lines on the same line."""
    lines = log.splitlines()
    for index, raw in enumerate(lines):
        parsed = _log_message(raw)
        if parsed is None or "error" not in raw.lower():
            continue
        label, line = stage.origin(parsed[0])
        parts = [parsed[1].strip()]
        for follow in lines[index + 1:]:
            more = _log_message(follow)
            if more is None:
                if not follow.strip():
                    break
                parts.append(follow.strip())
                continue
            text = _continuation(more[1]) if more[0] == parsed[0] else None
            if text is None:
                break
            parts.append(text)
        return f"{label}:{line}: {' '.join(parts)}"
    return f"{stage.label}: {log.strip().splitlines()[0] if log.strip() else 'compile failed'}"


def compile_stage(kind: str, stage: StageSource) -> int:
    """Compile one stage; raise ShaderCompileError naming the file and line on failure."""
    shader = GL.glCreateShader(STAGES[kind])
    GL.glShaderSource(shader, stage.text)
    GL.glCompileShader(shader)
    if not GL.glGetShaderiv(shader, GL.GL_COMPILE_STATUS):
        log = GL.glGetShaderInfoLog(shader)
        log = log.decode(errors="replace") if isinstance(log, bytes) else str(log)
        GL.glDeleteShader(shader)
        raise ShaderCompileError(f"{_first_error(stage, log)}\n{log.strip()}")
    return shader


def link_program(stages: dict[str, StageSource], label: str = "program", feedback: list[str] | None = None) -> int:
    """Compile every stage and link them into a program; the caller owns (and deletes) it.

    ``feedback`` names outputs of the last vertex-processing stage to capture with
    transform feedback (interleaved), e.g. to read tessellated grid vertices back.
    """
    shaders = []
    try:
        for kind, source in stages.items():
            shaders.append(compile_stage(kind, source))
        program = GL.glCreateProgram()
        for shader in shaders:
            GL.glAttachShader(program, shader)
        if feedback:
            names = (ctypes.c_char_p * len(feedback))(*(name.encode() for name in feedback))
            pointer = ctypes.cast(names, ctypes.POINTER(ctypes.POINTER(ctypes.c_char)))
            GL.glTransformFeedbackVaryings(program, len(feedback), pointer, GL.GL_INTERLEAVED_ATTRIBS)
        GL.glLinkProgram(program)
        if not GL.glGetProgramiv(program, GL.GL_LINK_STATUS):
            log = GL.glGetProgramInfoLog(program)
            log = log.decode(errors="replace") if isinstance(log, bytes) else str(log)
            GL.glDeleteProgram(program)
            raise ShaderCompileError(f"{label}: link failed: {log.strip()}")
        return program
    finally:
        for shader in shaders:
            GL.glDeleteShader(shader)
