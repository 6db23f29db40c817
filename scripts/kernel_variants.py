"""One build variant of the Chebyshev window's GPU kernel: its cold compile and its throughput.

Each variant runs in its own process (Warp fixes a module's options at its first load), so a GPU
lease compares variants by calling this once per variant, one after another, on one card:

    python scripts/kernel_variants.py LABEL '{"module": {"max_unroll": 4}}' 4096,16384
    python scripts/kernel_variants.py LABEL '{"kernel": {"cuda_max_registers": 128}}' 4096
    python scripts/kernel_variants.py LABEL '{"lanes": [32, 1]}' 4096        # a fixed lane layout

Another build is timed by its own checkout's copy of this script, with that checkout on
PYTHONPATH. The JSON sets Warp module options ("module"), kernel options ("kernel"), the lanes per replica and
of them per column ("lanes"), or "lineinfo" (for Nsight Compute's source view). It prints the
compile time of the variant's kernel (from an empty ``WARP_CACHE_PATH`` it is the cold build) and,
for each replica count (0: none), the lattice bead-updates/s of ``bench.throughput`` (static
eps = 0.2, W = 1000, best of two). docs/PERFORMANCE.md (issue 35) gives the numbers it measured.
"""

import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import warp as wp  # noqa: E402


def main(argv) -> int:
    if len(argv) < 2:
        print(__doc__)
        return 2
    label, spec = argv[0], json.loads(argv[1])
    sizes = [int(x) for x in argv[2].split(",") if int(x) > 0] if len(argv) > 2 else [4096]
    wp.config.quiet = True
    wp.config.lineinfo = bool(spec.get("lineinfo", False))
    from warpcrack.window.chebyshev import chebyshev_kernel

    kernel = chebyshev_kernel(False, 11)
    kernel.module.options.update(spec.get("module", {}))
    kernel.options.update(spec.get("kernel", {}))
    wp.init()
    device = wp.get_device("cuda:0")
    block = 64
    if "lanes" in spec:
        import warpcrack.window.stepper as region

        lanes = tuple(spec["lanes"])
        region.window_lanes = lambda span, rows, replicas, device: lanes
        block = lanes[0]
    start = time.perf_counter()
    wp.force_load(device=device, modules=[kernel.module], block_dim=block, max_workers=0)
    print(f"## {label} {spec}: compile (block_dim {block}) {time.perf_counter() - start:.2f} s", flush=True)
    import bench

    for R in sizes:
        best = max((bench.throughput(R, 1000, 10, "cuda:0", "active region, chebyshev") for _ in range(2)),
                   key=lambda run: run["lattice"])
        print(f"| {label} | {R} | lattice {best['lattice']:.3g} | stepped {best['stepped']:.3g} | "
              f"wall {best['wall']:.2f} s |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
