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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/block_cholesky.py:21
static wp::vec_t<2, wp::float32> solve_search_sums_0(
    wp::float32 var_grad,
    wp::float32 var_solution)
{
    //---------
    // primal vars
    wp::float32 var_0;
    wp::float32 var_1;
    wp::vec_t<2, wp::float32> var_2;
    //---------
    // forward
    // def solve_search_sums(grad: float, solution: float):                                   <L 22>
    // return wp.vec2(solution * solution, grad * solution)                                   <L 23>
    var_0 = wp::mul(var_solution, var_solution);
    var_1 = wp::mul(var_grad, var_solution);
    var_2 = wp::vec_t<2, wp::float32>(var_0, var_1);
    return var_2;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/block_cholesky.py:21
static void adj_solve_search_sums_0(
    wp::float32 var_grad,
    wp::float32 var_solution,
    wp::float32 & adj_grad,
    wp::float32 & adj_solution,
    wp::vec_t<2, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args__update_gradient_cholesky__locals__kernel_56fed8b4 {
    wp::array_t<wp::float32> ctx_grad_in;
    wp::array_t<wp::float32> h_in;
    wp::array_t<wp::int32> state_changed_count_in;
    wp::array_t<bool> ctx_done_in;
    wp::array_t<wp::float32> ctx_search_out;
    wp::array_t<wp::float32> ctx_search_dot_out;
    wp::array_t<wp::float32> ctx_newton_decrement_out;
};


template <bool wp_linear_contiguous>
static void _update_gradient_cholesky__locals__kernel_56fed8b4_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__update_gradient_cholesky__locals__kernel_56fed8b4 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args__update_gradient_cholesky__locals__kernel_56fed8b4 wp_contiguous_args;
    if constexpr (wp_linear_contiguous)
    {
        wp_contiguous_args = *_wp_args;
        wp_contiguous_args.state_changed_count_in.strides[0] = sizeof(wp::int32);
        wp_contiguous_args.ctx_done_in.strides[0] = sizeof(bool);
        wp_contiguous_args.ctx_search_dot_out.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.ctx_newton_decrement_out.strides[0] = sizeof(wp::float32);
        _wp_args = &wp_contiguous_args;
    }
    //---------
    // argument vars
    wp::array_t<wp::float32> var_ctx_grad_in = _wp_args->ctx_grad_in;
    wp::array_t<wp::float32> var_h_in = _wp_args->h_in;
    wp::array_t<wp::int32> var_state_changed_count_in = _wp_args->state_changed_count_in;
    wp::array_t<bool> var_ctx_done_in = _wp_args->ctx_done_in;
    wp::array_t<wp::float32> var_ctx_search_out = _wp_args->ctx_search_out;
    wp::array_t<wp::float32> var_ctx_search_dot_out = _wp_args->ctx_search_dot_out;
    wp::array_t<wp::float32> var_ctx_newton_decrement_out = _wp_args->ctx_newton_decrement_out;
    //---------
    // primal vars
    wp::int32 var_0;
    const wp::int32 var_1 = 14;
    bool* var_2;
    const wp::int32 var_3 = 1;
    bool var_4;
    const wp::int32 var_5 = 1;
    bool var_6;
    const bool var_7 = false;
    wp::array_t<wp::float32> var_8;
    wp::tuple_t<wp::int32, wp::int32> var_9;
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<14,14>, wp::tile_stride_t<14,1>>, true> var_10 = wp::tile_alloc_empty<wp::float32,wp::tile_shape_t<14,14>,wp::tile_stride_t<14,1>,false>();
    const wp::int32 var_11 = 0;
    const wp::int32 var_12 = 0;
    const wp::str var_13 = "upper";
    const wp::int32 var_14 = 0;
    wp::array_t<wp::float32> var_15;
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<14>, wp::tile_stride_t<1>>, true> var_16 = wp::tile_alloc_empty<wp::float32,wp::tile_shape_t<14>,wp::tile_stride_t<1>,false>();
    const wp::int32 var_17 = 0;
    const wp::str var_18 = "upper";
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<14>, wp::tile_stride_t<1>>, true> var_19 = wp::tile_alloc_empty<wp::float32,wp::tile_shape_t<14>,wp::tile_stride_t<1>,false>();
    const wp::int32 var_20 = 0;
    wp::tile_register_t<wp::vec_t<2, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<14>>> var_21 = wp::tile_register_t<wp::vec_t<2, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<14>>>{};
    wp::tile_shared_t<wp::vec_t<2, wp::float32>,wp::tile_layout_strided_t<wp::tile_shape_t<1>, wp::tile_stride_t<1>>, true> var_22 = wp::tile_alloc_empty<wp::vec_t<2, wp::float32>,wp::tile_shape_t<1>,wp::tile_stride_t<1>,false>();
    const wp::int32 var_23 = 0;
    wp::vec_t<2, wp::float32> var_24;
    const wp::int32 var_25 = 0;
    wp::float32 var_26;
    const wp::int32 var_27 = 1;
    wp::float32 var_28;
    wp::array_t<wp::float32> var_29;
    const wp::float32 var_30 = -1.0;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<14>>> var_31 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<14>>>{};
    const wp::int32 var_32 = 0;
    //---------
    // forward
    // def kernel(                                                                            <L 3023>
    // worldid = wp.tid()                                                                     <L 3034>
    var_0 = builtin_tid1d();
    // TILE_SIZE = wp.static(tile_size)                                                       <L 3035>
    // if ctx_done_in[worldid]:                                                               <L 3037>
    var_2 = wp::address(var_ctx_done_in, var_0);
    var_4 = wp::load(var_2, var_ctx_done_in, var_3);
    if (var_4) {
        // return                                                                             <L 3038>
        return;
    }
    var_6 = wp::load(var_2, var_ctx_done_in, var_5);
    // if wp.static(SKIP_NOFLIP):                                                             <L 3041>
    // mat_tile = wp.tile_load(h_in[worldid], shape=(TILE_SIZE, TILE_SIZE))                   <L 3045>
    var_8 = wp::view(var_h_in, var_0);
    var_9 = wp::tuple(var_1, var_1);
    var_10 = wp::tile_load<wp::float32, true, false, 14, 14>(var_8, var_11, var_12);
    // wp.tile_cholesky_inplace(mat_tile, fill_mode="upper")                                  <L 3046>
    wp::tile_cholesky_inplace<true, true>(var_14, var_10);
    // input_tile = wp.tile_load(ctx_grad_in[worldid], shape=TILE_SIZE)                       <L 3047>
    var_15 = wp::view(var_ctx_grad_in, var_0);
    var_16 = wp::tile_load<wp::float32, true, false, 14>(var_15, var_17);
    // output_tile = wp.tile_cholesky_solve(mat_tile, input_tile, fill_mode="upper")          <L 3048>
    var_19 = wp::tile_cholesky_solve<true>(var_20, var_10, var_16, var_19);
    // sums = wp.tile_reduce(wp.add, wp.tile_map(solve_search_sums, input_tile, output_tile))[0]       <L 3049>
    var_21 = wp::tile_binary_map(solve_search_sums_0, var_16, var_19);
    var_22 = wp::tile_reduce(wp::add, var_21);
    var_24 = wp::tile_extract(var_22, var_23);
    // ctx_search_dot_out[worldid] = sums[0]                                                  <L 3050>
    var_26 = wp::extract(var_24, var_25);
    wp::array_store(var_ctx_search_dot_out, var_0, var_26);
    // ctx_newton_decrement_out[worldid] = sums[1]                                            <L 3051>
    var_28 = wp::extract(var_24, var_27);
    wp::array_store(var_ctx_newton_decrement_out, var_0, var_28);
    // wp.tile_store(ctx_search_out[worldid], wp.tile_map(wp.mul, output_tile, -1.0))         <L 3052>
    var_29 = wp::view(var_ctx_search_out, var_0);
    var_31 = wp::tile_binary_map(wp::mul, var_19, var_30);
    wp::tile_store<wp::float32, true, false>(var_29, var_32, var_31);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _update_gradient_cholesky__locals__kernel_56fed8b4_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__update_gradient_cholesky__locals__kernel_56fed8b4 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _update_gradient_cholesky__locals__kernel_56fed8b4_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _update_gradient_cholesky__locals__kernel_56fed8b4_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _update_gradient_cholesky__locals__kernel_56fed8b4_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__update_gradient_cholesky__locals__kernel_56fed8b4 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && dim->size <= 0x7fffffff
        && ((_wp_args->state_changed_count_in.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->ctx_done_in.strides[0] == (int)sizeof(bool)) & (_wp_args->ctx_search_dot_out.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->ctx_newton_decrement_out.strides[0] == (int)sizeof(wp::float32)));
    if (wp_linear_contiguous)
        _update_gradient_cholesky__locals__kernel_56fed8b4_cpu_forward_tasks<true>(dim, _wp_args);
    else
        _update_gradient_cholesky__locals__kernel_56fed8b4_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _update_gradient_cholesky__locals__kernel_56fed8b4_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__update_gradient_cholesky__locals__kernel_56fed8b4 *_wp_args)
{
    _update_gradient_cholesky__locals__kernel_56fed8b4_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

