"""Exceptions raised by paper_lib.

Every error a user can cause (bad file, bad checksum, missing data, bad parameter) is a
subclass of :class:`PaperLibError`, so callers can catch one type and the command line can
print one line instead of a traceback.
"""


class PaperLibError(Exception):
    """Base class of every error paper_lib raises on purpose."""


class ParameterError(PaperLibError, ValueError):
    """A parameter or input array is out of range; the message names it and what was expected."""


# --- BVH parsing -------------------------------------------------------------------------


class BVHError(PaperLibError, ValueError):
    """A BVH file is malformed. The message starts with ``path:line:``."""

    def __init__(self, path, line, message):
        self.path = str(path)
        self.line = line
        where = f"{self.path}:{line}" if line is not None else self.path
        super().__init__(f"{where}: {message}")


class EmptyFileError(BVHError):
    """The file holds nothing (or only white space)."""


class TruncatedHierarchyError(BVHError):
    """The file ends inside the HIERARCHY section (unbalanced braces, missing OFFSET, ...)."""


class HierarchySyntaxError(BVHError):
    """A line in the HIERARCHY section is not what the grammar allows there."""


class UnknownChannelError(BVHError):
    """A CHANNELS line names a channel other than X/Y/Z position or rotation."""


class MissingMotionError(BVHError):
    """The hierarchy is complete but no MOTION section follows."""


class MotionHeaderError(BVHError):
    """The ``Frames:`` or ``Frame Time:`` line is missing or not a valid number."""


class ValueCountError(BVHError):
    """A motion line has a different number of values than the hierarchy declares channels."""


class NonNumericValueError(BVHError):
    """A motion line holds a value that is not a number."""


class NonFiniteValueError(BVHError):
    """A motion line holds NaN or infinity."""


class FrameCountError(BVHError):
    """The ``Frames:`` count does not match the number of motion lines."""


# --- Data registry -----------------------------------------------------------------------


class DataError(PaperLibError):
    """Base class of errors about resolving the motion-capture files."""


class UnknownTrialError(DataError, KeyError):
    """The trial id is not in data/trials.tsv."""

    def __str__(self):  # KeyError would quote the message
        return self.args[0]


class ChecksumError(DataError):
    """A file's sha256 does not match the registry; the message names the file and both hashes."""


class DataUnavailableError(DataError):
    """The file is neither cached nor in the mirror, and the download failed (e.g. offline)."""
