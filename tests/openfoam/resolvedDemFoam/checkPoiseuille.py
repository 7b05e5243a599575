"""Body-force plane Poiseuille flow between walls: the velocity at the cell
centres of the final time against u(y) = g y (H - y) / (2 nu); fails when the
largest error exceeds 1e-2 of the peak g H^2 / (8 nu)."""
import sys
from foamFields import latest_time, internal_field

case = sys.argv[1]
g, nu, H, nx, ny, nz = 80.0, 1e-6, 10e-6, 4, 20, 4
U = internal_field(f"{case}/{latest_time(case)}/U")
assert len(U) == nx * ny * nz, len(U)
peak = g * H**2 / (8 * nu)
dy = H / ny
error = 0.0
for c, u in enumerate(U):
    j = (c // nx) % ny
    y = (j + 0.5) * dy
    exact = g * y * (H - y) / (2 * nu)
    error = max(error, abs(u[0] - exact) / peak, abs(u[1]) / peak, abs(u[2]) / peak)
print(f"Poiseuille: {ny} cells across, peak {peak:.6g} m/s, "
      f"largest error {error:.3e} of the peak (limit 1e-2)")
if not error < 1e-2:
    print("FAILED")
    sys.exit(1)
print("passed")
