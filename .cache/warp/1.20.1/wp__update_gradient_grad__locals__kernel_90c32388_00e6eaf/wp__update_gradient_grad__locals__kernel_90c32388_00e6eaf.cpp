#define WP_NO_BFLOAT16

#define WP_TILE_BLOCK_DIM 1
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

struct wp_args__update_gradient_grad__locals__kernel_1d29a261 {
    wp::array_t<wp::float32> qfrc_smooth_in;
    wp::array_t<wp::float32> qfrc_constraint_in;
    wp::array_t<wp::float32> efc_Ma_in;
    wp::array_t<wp::int32> state_changed_count_in;
    wp::array_t<bool> ctx_done_in;
    wp::array_t<wp::float32> ctx_grad_out;
    wp::array_t<wp::float32> ctx_grad_dot_out;
};


template <bool wp_linear_contiguous>
static void _update_gradient_grad__locals__kernel_1d29a261_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__update_gradient_grad__locals__kernel_1d29a261 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_qfrc_smooth_in = _wp_args->qfrc_smooth_in;
    wp::array_t<wp::float32> var_qfrc_constraint_in = _wp_args->qfrc_constraint_in;
    wp::array_t<wp::float32> var_efc_Ma_in = _wp_args->efc_Ma_in;
    wp::array_t<wp::int32> var_state_changed_count_in = _wp_args->state_changed_count_in;
    wp::array_t<bool> var_ctx_done_in = _wp_args->ctx_done_in;
    wp::array_t<wp::float32> var_ctx_grad_out = _wp_args->ctx_grad_out;
    wp::array_t<wp::float32> var_ctx_grad_dot_out = _wp_args->ctx_grad_dot_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    bool* var_2;
    const wp::int32 var_3 = 1;
    bool var_4;
    const wp::int32 var_5 = 1;
    bool var_6;
    const bool var_7 = false;
    wp::float32* var_8;
    wp::float32* var_9;
    wp::float32 var_10;
    const wp::int32 var_11 = 2;
    wp::float32 var_12;
    const wp::int32 var_13 = 2;
    wp::float32 var_14;
    wp::float32* var_15;
    wp::float32 var_16;
    const wp::int32 var_17 = 2;
    wp::float32 var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    //---------
    // forward
    // def kernel(                                                                            <L 2383>
    // worldid, dofid = wp.tid()                                                              <L 2395>
    builtin_tid2d(var_0, var_1);
    // if ctx_done_in[worldid]:                                                               <L 2397>
    var_2 = wp::address(var_ctx_done_in, var_0);
    var_4 = wp::load(var_2, var_ctx_done_in, var_3);
    if (var_4) {
        // return                                                                             <L 2398>
        return;
    }
    var_6 = wp::load(var_2, var_ctx_done_in, var_5);
    // if wp.static(STABLE_FAST):                                                             <L 2401>
    // grad = efc_Ma_in[worldid, dofid] - qfrc_smooth_in[worldid, dofid] - qfrc_constraint_in[worldid, dofid]       <L 2405>
    var_8 = wp::address(var_efc_Ma_in, var_0, var_1);
    var_9 = wp::address(var_qfrc_smooth_in, var_0, var_1);
    var_12 = wp::load(var_8, var_efc_Ma_in, var_11);
    var_14 = wp::load(var_9, var_qfrc_smooth_in, var_13);
    var_10 = wp::sub(var_12, var_14);
    var_15 = wp::address(var_qfrc_constraint_in, var_0, var_1);
    var_18 = wp::load(var_15, var_qfrc_constraint_in, var_17);
    var_16 = wp::sub(var_10, var_18);
    // ctx_grad_out[worldid, dofid] = grad                                                    <L 2406>
    wp::array_store(var_ctx_grad_out, var_0, var_1, var_16);
    // wp.atomic_add(ctx_grad_dot_out, worldid, grad * grad)                                  <L 2407>
    var_19 = wp::mul(var_16, var_16);
    var_20 = wp::atomic_add(var_ctx_grad_dot_out, var_0, var_19);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _update_gradient_grad__locals__kernel_1d29a261_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_gradient_grad__locals__kernel_1d29a261 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _update_gradient_grad__locals__kernel_1d29a261_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _update_gradient_grad__locals__kernel_1d29a261_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _update_gradient_grad__locals__kernel_1d29a261_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_gradient_grad__locals__kernel_1d29a261 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _update_gradient_grad__locals__kernel_1d29a261_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _update_gradient_grad__locals__kernel_1d29a261_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_gradient_grad__locals__kernel_1d29a261 *_wp_args)
{
    _update_gradient_grad__locals__kernel_1d29a261_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

