#define WP_NO_BFLOAT16

#define WP_TILE_BLOCK_DIM 256
#define WP_NO_CRT
#include "builtin.h"
#include "deterministic.h"

#define builtin_tid1d() wp::linear_tid<wp_linear_tid>(task_index, dim)
#define builtin_tid2d(x, y) wp::tid(x, y, task_index, dim)
#define builtin_tid3d(x, y, z) wp::tid(x, y, z, task_index, dim)
#define builtin_tid4d(x, y, z, w) wp::tid(x, y, z, w, task_index, dim)

#define builtin_block_dim() wp::block_dim()


// avoid namespacing of float type for casting to float type, this is to avoid wp::float(x), which is not valid in C++
#define float(x) cast_float(x)
#define adj_float(x, adj_x, adj_ret) adj_cast_float(x, adj_x, adj_ret)

#define int(x) cast_int(x)
#define adj_int(x, adj_x, adj_ret) adj_cast_int(x, adj_x, adj_ret)

struct wp_args_find_crack_tips_4d49a9b9 {
    wp::array_t<wp::uint8> bonds;
    wp::int32 crack_row;
    wp::array_t<wp::int32> tip;
};


template <bool wp_linear_contiguous>
static void find_crack_tips_4d49a9b9_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args_find_crack_tips_4d49a9b9 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::uint8> var_bonds = _wp_args->bonds;
    wp::int32 var_crack_row = _wp_args->crack_row;
    wp::array_t<wp::int32> var_tip = _wp_args->tip;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::uint8* var_2;
    const wp::uint8 var_3 = 1;
    wp::uint8 var_4;
    const wp::int32 var_5 = 3;
    wp::uint8 var_6;
    const wp::int32 var_7 = 0;
    wp::uint8 var_8;
    bool var_9;
    wp::int32 var_10;
    //---------
    // forward
    // def find_crack_tips(                                                                   <L 280>
    // r, i = wp.tid()                                                                        <L 289>
    builtin_tid2d(var_0, var_1);
    // if (bonds[r, crack_row, i] & BOND_UP) != wp.uint8(0):                                  <L 290>
    var_2 = wp::address(var_bonds, var_0, var_crack_row, var_1);
    var_6 = wp::load(var_2, var_bonds, var_5);
    var_4 = wp::bit_and(var_6, var_3);
    var_8 = wp::uint8(var_7);
    var_9 = (var_4 != var_8);
    if (var_9) {
        // wp.atomic_min(tip, r, i)                                                           <L 291>
        var_10 = wp::atomic_min(var_tip, var_0, var_1);
    }
}



struct find_crack_tips_4d49a9b9_cpu_block_payload_forward
{
    wp_args_find_crack_tips_4d49a9b9* args;
    wp::tile_shared_storage_t* tile_mem;
    size_t block_first;
};

static void find_crack_tips_4d49a9b9_cpu_block_thunk_forward(
    void* dim_ptr, size_t, int lane, void* payload_ptr)
{
    wp::launch_bounds_t<2>* dim = (wp::launch_bounds_t<2>*)dim_ptr;
    find_crack_tips_4d49a9b9_cpu_block_payload_forward* payload = (find_crack_tips_4d49a9b9_cpu_block_payload_forward*)payload_ptr;
    wp::tile_shared_storage_t::bind(payload->tile_mem);
    const size_t task_index = payload->block_first + (size_t)lane;
    find_crack_tips_4d49a9b9_cpu_kernel_forward<false>(*dim, task_index, payload->args);
}

extern "C" {

// Python CPU entry points
WP_API void find_crack_tips_4d49a9b9_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args_find_crack_tips_4d49a9b9 *_wp_args)
{
    constexpr size_t block_dim = (size_t)WP_TILE_BLOCK_DIM;
    const size_t total = dim->size;
    size_t block_first = 0;
    size_t block_id = 0;

    while (block_first < total)
    {
        const size_t remaining = total - block_first;
        const int active_count = (int)(remaining < block_dim ? remaining : block_dim);
        wp::tile_shared_storage_t tile_mem;
        find_crack_tips_4d49a9b9_cpu_block_payload_forward payload = { _wp_args, &tile_mem, block_first };
        if (!wp_cpu_run_block(
                WP_TILE_BLOCK_DIM, active_count, &find_crack_tips_4d49a9b9_cpu_block_thunk_forward, dim, block_id, &payload))
            return;
        block_first += (size_t)active_count;
        ++block_id;
    }
}

} // extern C

