"""The exact discretisation's two numeric kernels: the matrix exponential of small matrices, and
the linear recurrence x_k+1 = Φ_k x_k + d_k for all samples at once."""

from __future__ import annotations

from typing import Any


def expm(matrix: Any, np: Any) -> Any:
    """e^M by scaling and squaring of the Taylor series (to double precision once the norm is
    at most 1/2). numpy's matrix products only: scipy's expm calls threaded LAPACK, whose start-up
    costs a hundred times the work on matrices this small."""
    norm = float(np.abs(matrix).sum(axis=0).max()) if matrix.size else 0.0
    squarings = max(0, int(np.ceil(np.log2(norm))) + 1) if norm > 0 else 0
    scaled = matrix / 2.0**squarings
    result = np.eye(len(matrix))
    term = np.eye(len(matrix))
    for k in range(1, 40):
        term = term @ scaled / k
        result = result + term
        if np.abs(term).max() <= 1e-18 * np.abs(result).max():
            break
    for _ in range(squarings):
        result = result @ result
    return result


def recurrence(phis: Any, index: Any, drive: Any, x0: Any, np: Any) -> Any:
    """x_0 = x0, x_k+1 = Φ_k x_k + drive_k for every k at once: a prefix scan in log2 N
    vectorised steps (Hillis-Steele) instead of N small products in Python. Each step adds the
    contribution from ``step`` samples back, carried by the product of the Φs between."""
    count = len(drive) + 1
    z = np.empty((count, len(x0)))
    z[0] = x0
    z[1:] = drive
    if len(phis) == 1:
        power = phis[0]
        step = 1
        while step < count:
            z[step:] = z[step:] + z[:-step] @ power.T
            power = power @ power
            step *= 2
        return z
    # Φ of the interval ending at each sample; the first sample has none.
    carry = np.empty((count, len(x0), len(x0)))
    carry[0] = np.eye(len(x0))
    carry[1:] = phis[index]
    step = 1
    while step < count:
        z[step:] = z[step:] + np.einsum("kij,kj->ki", carry[step:], z[:-step])
        carry[step:] = np.einsum("kij,kjl->kil", carry[step:], carry[:-step])
        step *= 2
    return z
