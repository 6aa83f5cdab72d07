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

struct wp_args__update_gradient_zero_grad_dot__locals__kernel_382f12e9 {
    wp::array_t<wp::int32> state_changed_count_in;
    wp::array_t<wp::float32> ctx_alpha_in;
    wp::array_t<bool> ctx_done_in;
    wp::array_t<wp::float32> ctx_grad_dot_out;
    wp::array_t<wp::float32> ctx_newton_decrement_out;
    wp::array_t<wp::float32> ctx_grad_scale_out;
    wp::array_t<bool> ctx_search_unchanged_out;
};


template <bool wp_linear_contiguous>
static void _update_gradient_zero_grad_dot__locals__kernel_382f12e9_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__update_gradient_zero_grad_dot__locals__kernel_382f12e9 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args__update_gradient_zero_grad_dot__locals__kernel_382f12e9 wp_contiguous_args;
    if constexpr (wp_linear_contiguous)
    {
        wp_contiguous_args = *_wp_args;
        wp_contiguous_args.state_changed_count_in.strides[0] = sizeof(wp::int32);
        wp_contiguous_args.ctx_alpha_in.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.ctx_done_in.strides[0] = sizeof(bool);
        wp_contiguous_args.ctx_grad_dot_out.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.ctx_newton_decrement_out.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.ctx_grad_scale_out.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.ctx_search_unchanged_out.strides[0] = sizeof(bool);
        _wp_args = &wp_contiguous_args;
    }
    //---------
    // argument vars
    wp::array_t<wp::int32> var_state_changed_count_in = _wp_args->state_changed_count_in;
    wp::array_t<wp::float32> var_ctx_alpha_in = _wp_args->ctx_alpha_in;
    wp::array_t<bool> var_ctx_done_in = _wp_args->ctx_done_in;
    wp::array_t<wp::float32> var_ctx_grad_dot_out = _wp_args->ctx_grad_dot_out;
    wp::array_t<wp::float32> var_ctx_newton_decrement_out = _wp_args->ctx_newton_decrement_out;
    wp::array_t<wp::float32> var_ctx_grad_scale_out = _wp_args->ctx_grad_scale_out;
    wp::array_t<bool> var_ctx_search_unchanged_out = _wp_args->ctx_search_unchanged_out;
    //---------
    // primal vars
    wp::int32 var_0;
    const bool var_1 = true;
    bool var_2;
    bool* var_3;
    const wp::int32 var_4 = 1;
    bool var_5;
    wp::int32* var_6;
    const wp::int32 var_7 = 0;
    bool var_8;
    const wp::int32 var_9 = 1;
    wp::int32 var_10;
    bool* var_11;
    const wp::int32 var_12 = 1;
    bool var_13;
    const wp::int32 var_14 = 1;
    bool var_15;
    const bool var_16 = true;
    wp::int32* var_17;
    const wp::int32 var_18 = 0;
    bool var_19;
    const wp::int32 var_20 = 1;
    wp::int32 var_21;
    wp::float32* var_22;
    wp::float32 var_23;
    const wp::int32 var_24 = 1;
    wp::float32 var_25;
    wp::float32* var_26;
    wp::float32 var_27;
    const wp::int32 var_28 = 1;
    wp::float32 var_29;
    const wp::float32 var_30 = 0.0;
    wp::float32 var_31;
    const wp::float32 var_32 = 0.0;
    bool var_33;
    wp::float32 var_34;
    wp::float32 var_35;
    wp::float32 var_36;
    wp::float32* var_37;
    wp::float32 var_38;
    wp::float32 var_39;
    wp::float32* var_40;
    wp::float32 var_41;
    wp::float32 var_42;
    const wp::float32 var_43 = 0.0;
    const wp::float32 var_44 = 0.0;
    const wp::float32 var_45 = 1.0;
    //---------
    // forward
    // def kernel(                                                                            <L 2331>
    // worldid = wp.tid()                                                                     <L 2342>
    var_0 = builtin_tid1d();
    // if wp.static(STABLE_FAST):                                                             <L 2344>
    // ctx_search_unchanged_out[worldid] = ctx_done_in[worldid] or state_changed_count_in[worldid] == 0       <L 2345>
    var_3 = wp::address(var_ctx_done_in, var_0);
    var_5 = wp::load(var_3, var_ctx_done_in, var_4);
    var_2 = var_5;
    if (!var_2) {
        var_6 = wp::address(var_state_changed_count_in, var_0);
        var_10 = wp::load(var_6, var_state_changed_count_in, var_9);
        var_8 = (var_10 == var_7);
        var_2 = var_2 || var_8;
    }
    wp::array_store(var_ctx_search_unchanged_out, var_0, var_2);
    // if ctx_done_in[worldid]:                                                               <L 2349>
    var_11 = wp::address(var_ctx_done_in, var_0);
    var_13 = wp::load(var_11, var_ctx_done_in, var_12);
    if (var_13) {
        // return                                                                             <L 2350>
        return;
    }
    var_15 = wp::load(var_11, var_ctx_done_in, var_14);
    // if wp.static(STABLE_FAST):                                                             <L 2355>
    // if state_changed_count_in[worldid] == 0:                                               <L 2356>
    var_17 = wp::address(var_state_changed_count_in, var_0);
    var_21 = wp::load(var_17, var_state_changed_count_in, var_20);
    var_19 = (var_21 == var_18);
    if (var_19) {
        // sigma = ctx_grad_scale_out[worldid]                                                <L 2357>
        var_22 = wp::address(var_ctx_grad_scale_out, var_0);
        var_25 = wp::load(var_22, var_ctx_grad_scale_out, var_24);
        var_23 = wp::copy(var_25);
        // new_sigma = sigma - ctx_alpha_in[worldid]                                          <L 2358>
        var_26 = wp::address(var_ctx_alpha_in, var_0);
        var_29 = wp::load(var_26, var_ctx_alpha_in, var_28);
        var_27 = wp::sub(var_23, var_29);
        // ratio = float(0.0)                                                                 <L 2359>
        var_31 = wp::float(var_30);
        // if sigma != 0.0:                                                                   <L 2360>
        var_33 = (var_23 != var_32);
        if (var_33) {
            // ratio = new_sigma / sigma                                                      <L 2361>
            var_34 = wp::div(var_27, var_23);
        }
        var_35 = wp::where(var_33, var_34, var_31);
        // ratio_sq = ratio * ratio                                                           <L 2362>
        var_36 = wp::mul(var_35, var_35);
        // ctx_grad_dot_out[worldid] *= ratio_sq                                              <L 2363>
        var_37 = wp::address(var_ctx_grad_dot_out, var_0);
        var_39 = wp::load(var_37);
        var_38 = wp::mul(var_39, var_36);
        wp::array_store(var_ctx_grad_dot_out, var_0, var_38);
        // ctx_newton_decrement_out[worldid] *= ratio_sq                                      <L 2364>
        var_40 = wp::address(var_ctx_newton_decrement_out, var_0);
        var_42 = wp::load(var_40);
        var_41 = wp::mul(var_42, var_36);
        wp::array_store(var_ctx_newton_decrement_out, var_0, var_41);
        // ctx_grad_scale_out[worldid] = new_sigma                                            <L 2365>
        wp::array_store(var_ctx_grad_scale_out, var_0, var_27);
        // return                                                                             <L 2366>
        return;
    }
    // ctx_grad_dot_out[worldid] = 0.0                                                        <L 2368>
    wp::array_store(var_ctx_grad_dot_out, var_0, var_43);
    // ctx_newton_decrement_out[worldid] = 0.0                                                <L 2369>
    wp::array_store(var_ctx_newton_decrement_out, var_0, var_44);
    // ctx_grad_scale_out[worldid] = 1.0                                                      <L 2370>
    wp::array_store(var_ctx_grad_scale_out, var_0, var_45);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _update_gradient_zero_grad_dot__locals__kernel_382f12e9_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__update_gradient_zero_grad_dot__locals__kernel_382f12e9 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _update_gradient_zero_grad_dot__locals__kernel_382f12e9_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _update_gradient_zero_grad_dot__locals__kernel_382f12e9_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _update_gradient_zero_grad_dot__locals__kernel_382f12e9_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__update_gradient_zero_grad_dot__locals__kernel_382f12e9 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && dim->size <= 0x7fffffff
        && ((_wp_args->state_changed_count_in.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->ctx_alpha_in.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->ctx_done_in.strides[0] == (int)sizeof(bool)) & (_wp_args->ctx_grad_dot_out.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->ctx_newton_decrement_out.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->ctx_grad_scale_out.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->ctx_search_unchanged_out.strides[0] == (int)sizeof(bool)));
    if (wp_linear_contiguous)
        _update_gradient_zero_grad_dot__locals__kernel_382f12e9_cpu_forward_tasks<true>(dim, _wp_args);
    else
        _update_gradient_zero_grad_dot__locals__kernel_382f12e9_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _update_gradient_zero_grad_dot__locals__kernel_382f12e9_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__update_gradient_zero_grad_dot__locals__kernel_382f12e9 *_wp_args)
{
    _update_gradient_zero_grad_dot__locals__kernel_382f12e9_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

