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

struct wp_args__update_gradient_grad__locals__kernel_214c673c {
    wp::array_t<wp::float32> qfrc_smooth_in;
    wp::array_t<wp::float32> qfrc_constraint_in;
    wp::array_t<wp::float32> efc_Ma_in;
    wp::array_t<wp::int32> state_changed_count_in;
    wp::array_t<bool> ctx_done_in;
    wp::array_t<wp::float32> ctx_grad_out;
    wp::array_t<wp::float32> ctx_grad_dot_out;
};


template <bool wp_linear_contiguous>
static void _update_gradient_grad__locals__kernel_214c673c_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__update_gradient_grad__locals__kernel_214c673c *_wp_args)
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
    const bool var_7 = true;
    wp::int32* var_8;
    const wp::int32 var_9 = 0;
    bool var_10;
    const wp::int32 var_11 = 1;
    wp::int32 var_12;
    wp::float32* var_13;
    wp::float32* var_14;
    wp::float32 var_15;
    const wp::int32 var_16 = 2;
    wp::float32 var_17;
    const wp::int32 var_18 = 2;
    wp::float32 var_19;
    wp::float32* var_20;
    wp::float32 var_21;
    const wp::int32 var_22 = 2;
    wp::float32 var_23;
    wp::float32 var_24;
    wp::float32 var_25;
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
    // if state_changed_count_in[worldid] == 0:                                               <L 2402>
    var_8 = wp::address(var_state_changed_count_in, var_0);
    var_12 = wp::load(var_8, var_state_changed_count_in, var_11);
    var_10 = (var_12 == var_9);
    if (var_10) {
        // return                                                                             <L 2403>
        return;
    }
    // grad = efc_Ma_in[worldid, dofid] - qfrc_smooth_in[worldid, dofid] - qfrc_constraint_in[worldid, dofid]       <L 2405>
    var_13 = wp::address(var_efc_Ma_in, var_0, var_1);
    var_14 = wp::address(var_qfrc_smooth_in, var_0, var_1);
    var_17 = wp::load(var_13, var_efc_Ma_in, var_16);
    var_19 = wp::load(var_14, var_qfrc_smooth_in, var_18);
    var_15 = wp::sub(var_17, var_19);
    var_20 = wp::address(var_qfrc_constraint_in, var_0, var_1);
    var_23 = wp::load(var_20, var_qfrc_constraint_in, var_22);
    var_21 = wp::sub(var_15, var_23);
    // ctx_grad_out[worldid, dofid] = grad                                                    <L 2406>
    wp::array_store(var_ctx_grad_out, var_0, var_1, var_21);
    // wp.atomic_add(ctx_grad_dot_out, worldid, grad * grad)                                  <L 2407>
    var_24 = wp::mul(var_21, var_21);
    var_25 = wp::atomic_add(var_ctx_grad_dot_out, var_0, var_24);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _update_gradient_grad__locals__kernel_214c673c_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_gradient_grad__locals__kernel_214c673c *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _update_gradient_grad__locals__kernel_214c673c_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _update_gradient_grad__locals__kernel_214c673c_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _update_gradient_grad__locals__kernel_214c673c_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_gradient_grad__locals__kernel_214c673c *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _update_gradient_grad__locals__kernel_214c673c_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _update_gradient_grad__locals__kernel_214c673c_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_gradient_grad__locals__kernel_214c673c *_wp_args)
{
    _update_gradient_grad__locals__kernel_214c673c_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

