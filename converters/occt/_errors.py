"""The one table translating OCCT (OCP) exceptions into surfbridge's KernelError, and the door decorator."""

from __future__ import annotations

import functools
import re
from collections.abc import Callable
from typing import ParamSpec, TypeVar

from ..core.errors import KernelError, SurfbridgeError

__all__ = ["OCCT_CODES", "code_for", "is_occt_exception", "translate", "occt_door"]

P = ParamSpec("P")
R = TypeVar("R")

#: OCCT exception class name -> KernelError code. OCP binds every OCCT exception as a direct subclass
#: of ``Exception`` (``except Standard_Failure`` does not catch ``Standard_ConstructionError``), so the
#: classes are recognised by the module they live in (``OCP.*``) and looked up here by name. A class
#: missing from the table gets ``occt_<snake_case name>`` (see ``code_for``); the test suite checks that
#: every name below exists in the installed OCP and that every OCP exception class gets a code.
OCCT_CODES: dict[str, str] = {
    # Standard: the base failures most algorithms raise.
    "Standard_Failure": "occt_failure",
    "Standard_ConstructionError": "occt_construction_error",
    "Standard_DomainError": "occt_domain_error",
    "Standard_OutOfRange": "occt_out_of_range",
    "Standard_RangeError": "occt_range_error",
    "Standard_DimensionError": "occt_dimension_error",
    "Standard_DimensionMismatch": "occt_dimension_mismatch",
    "Standard_NullObject": "occt_null_object",
    "Standard_NullValue": "occt_null_value",
    "Standard_NegativeValue": "occt_negative_value",
    "Standard_NoSuchObject": "occt_no_such_object",
    "Standard_NoMoreObject": "occt_no_more_object",
    "Standard_TypeMismatch": "occt_type_mismatch",
    "Standard_NotImplemented": "occt_not_implemented",
    "Standard_NumericError": "occt_numeric_error",
    "Standard_DivideByZero": "occt_divide_by_zero",
    "Standard_Overflow": "occt_overflow",
    "Standard_Underflow": "occt_underflow",
    "Standard_OutOfMemory": "occt_out_of_memory",
    "Standard_ProgramError": "occt_program_error",
    "Standard_MultiplyDefined": "occt_multiply_defined",
    "Standard_ImmutableObject": "occt_immutable_object",
    "Standard_AbortiveTransaction": "occt_abortive_transaction",
    # StdFail: an algorithm was asked for a result it did not compute.
    "StdFail_NotDone": "occt_not_done",
    "StdFail_InfiniteSolutions": "occt_infinite_solutions",
    "StdFail_Undefined": "occt_undefined",
    "StdFail_UndefinedDerivative": "occt_undefined_derivative",
    "StdFail_UndefinedValue": "occt_undefined_value",
    # Geometry and topology met at the door.
    "Geom_UndefinedDerivative": "occt_undefined_derivative",
    "Geom_UndefinedValue": "occt_undefined_value",
    "gp_VectorWithNullMagnitude": "occt_null_vector",
    "LProp_BadContinuity": "occt_bad_continuity",
    "LProp_NotDefined": "occt_not_defined",
    "TopoDS_FrozenShape": "occt_frozen_shape",
    "TopoDS_LockedShape": "occt_locked_shape",
    "TopoDS_UnCompatibleShapes": "occt_incompatible_shapes",
    "math_SingularMatrix": "occt_singular_matrix",
    "math_NotSquare": "occt_not_square",
    # Exchange (STEP / IGES / BREP).
    "Interface_CheckFailure": "occt_check_failure",
    "Interface_InterfaceError": "occt_interface_error",
    "Interface_InterfaceMismatch": "occt_interface_mismatch",
    "Transfer_TransferFailure": "occt_transfer_failure",
    "Transfer_TransferDeadLoop": "occt_transfer_dead_loop",
    "Storage_StreamFormatError": "occt_stream_format_error",
    "Storage_StreamModeError": "occt_stream_mode_error",
    "Storage_StreamReadError": "occt_stream_read_error",
    "Storage_StreamWriteError": "occt_stream_write_error",
    # Signals turned into exceptions (only when OSD::SetSignal is active).
    "OSD_Exception": "occt_os_exception",
    "OSD_Signal": "occt_signal",
    "OSD_SIGSEGV": "occt_sigsegv",
}


def is_occt_exception(cls: type[BaseException]) -> bool:
    """True for an exception class bound by OCP (an OCCT ``Standard_Failure`` subclass in C++)."""
    module = getattr(cls, "__module__", "") or ""
    return issubclass(cls, Exception) and (module == "OCP" or module.startswith("OCP."))


def code_for(cls: type[BaseException]) -> str | None:
    """The KernelError code of an OCCT exception class, or None for a non-OCCT exception.

    Args:
        cls: the exception class.

    Returns:
        ``OCCT_CODES[name]`` when listed; otherwise ``occt_`` + the snake-cased class name without
        its package prefix (``Units_NoSuchUnit`` -> ``occt_no_such_unit``); None when ``cls`` is not
        an OCP class.
    """
    if not is_occt_exception(cls):
        return None
    name = cls.__name__
    if name in OCCT_CODES:
        return OCCT_CODES[name]
    tail = name.split("_", 1)[1] if "_" in name else name
    snake = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", tail).lower().replace("__", "_")
    return f"occt_{snake}"


def translate(exc: BaseException, where: str) -> KernelError | None:
    """A KernelError for an OCCT exception (None for anything else).

    Args:
        exc: the exception raised inside OCCT.
        where: the public function it was raised in (prefixes the message).
    """
    code = code_for(type(exc))
    if code is None:
        return None
    detail = str(exc).strip() or "(no message)"
    return KernelError(f"OCCT {type(exc).__name__} in {where}: {detail}", code=code)


def occt_door(func: Callable[P, R]) -> Callable[P, R]:
    """Decorate a public door function: OCCT exceptions leave it as KernelError (``raise ... from``).

    surfbridge's own errors and Python errors pass through unchanged.
    """

    @functools.wraps(func)
    def wrapper(*args: P.args, **kwargs: P.kwargs) -> R:
        try:
            return func(*args, **kwargs)
        except SurfbridgeError:
            raise
        except Exception as exc:
            err = translate(exc, func.__name__)
            if err is None:
                raise
            raise err from exc

    return wrapper
