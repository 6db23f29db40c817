"""The CUDA build of every kernel module, through NVRTC: no GPU is needed, so the GPU-only
paths (block barriers, the lane layouts) are compiled on CPU-only CI too.

Warp builds the CPU and CUDA code from one source; this checks the CUDA half compiles. What
runs there is checked on a GPU machine (tests/window/test_region.py, ../shared/gpu/README.md).
"""

import importlib

import pytest
import warp as wp

from warp._src.context import runtime

KERNEL_MODULES = ["warpcrack.kernels", "warpcrack.models.multi_kernels", "warpcrack.models.single_kernels",
                  "warpcrack.models.zener_kernels", "warpcrack.vitrification_kernels", "warpcrack.window.rk4",
                  "warpcrack.window.wake", "chebyshev blocks of lanes"]


def module_of(name):
    if name == "chebyshev blocks of lanes":  # a kernel factory's own module (the GPU variant)
        from warpcrack.window.chebyshev import chebyshev_kernel
        return chebyshev_kernel(False, 11).module
    importlib.import_module(name)
    return name


@pytest.mark.skipif(not getattr(runtime, "nvrtc_supported_archs", None), reason="this Warp build has no NVRTC")
@pytest.mark.parametrize("name", KERNEL_MODULES)
def test_cuda_kernels_compile_for_an_h100(name, tmp_path):
    artifacts = wp.compile_aot_module(module_of(name), arch=90, module_dir=tmp_path)
    assert artifacts and all(path.stat().st_size > 0 for path in artifacts)
