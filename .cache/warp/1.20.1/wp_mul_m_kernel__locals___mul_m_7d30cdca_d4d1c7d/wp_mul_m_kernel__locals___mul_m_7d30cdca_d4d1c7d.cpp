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

struct wp_args_mul_m_kernel__locals___mul_m_9c0838e9 {
    wp::array_t<wp::int32> M_mulm_rowadr;
    wp::array_t<wp::int32> M_mulm_col;
    wp::array_t<wp::int32> M_mulm_madr;
    wp::array_t<wp::float32> M_in;
    wp::array_t<wp::float32> vec;
    wp::array_t<bool> skip;
    wp::array_t<wp::float32> res;
};


template <bool wp_linear_contiguous>
static void mul_m_kernel__locals___mul_m_9c0838e9_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args_mul_m_kernel__locals___mul_m_9c0838e9 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_M_mulm_rowadr = _wp_args->M_mulm_rowadr;
    wp::array_t<wp::int32> var_M_mulm_col = _wp_args->M_mulm_col;
    wp::array_t<wp::int32> var_M_mulm_madr = _wp_args->M_mulm_madr;
    wp::array_t<wp::float32> var_M_in = _wp_args->M_in;
    wp::array_t<wp::float32> var_vec = _wp_args->vec;
    wp::array_t<bool> var_skip = _wp_args->skip;
    wp::array_t<wp::float32> var_res = _wp_args->res;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    const bool var_2 = true;
    bool* var_3;
    const wp::int32 var_4 = 1;
    bool var_5;
    const wp::int32 var_6 = 1;
    bool var_7;
    const wp::float32 var_8 = 0.0;
    wp::float32 var_9;
    wp::int32* var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    const wp::int32 var_14 = 1;
    wp::int32 var_15;
    wp::int32* var_16;
    wp::int32 var_17;
    const wp::int32 var_18 = 1;
    wp::int32 var_19;
    wp::range_t var_20;
    wp::int32 var_21;
    wp::int32* var_22;
    wp::int32 var_23;
    const wp::int32 var_24 = 1;
    wp::int32 var_25;
    wp::int32* var_26;
    wp::int32 var_27;
    const wp::int32 var_28 = 1;
    wp::int32 var_29;
    wp::float32* var_30;
    wp::float32* var_31;
    wp::float32 var_32;
    const wp::int32 var_33 = 2;
    wp::float32 var_34;
    const wp::int32 var_35 = 2;
    wp::float32 var_36;
    wp::float32 var_37;
    //---------
    // forward
    // def _mul_m(                                                                            <L 861>
    // worldid, dofid = wp.tid()                                                              <L 875>
    builtin_tid2d(var_0, var_1);
    // if wp.static(check_skip):                                                              <L 877>
    // if skip[worldid]:                                                                      <L 878>
    var_3 = wp::address(var_skip, var_0);
    var_5 = wp::load(var_3, var_skip, var_4);
    if (var_5) {
        // return                                                                             <L 879>
        return;
    }
    var_7 = wp::load(var_3, var_skip, var_6);
    // acc = float(0.0)                                                                       <L 882>
    var_9 = wp::float(var_8);
    // start = M_mulm_rowadr[dofid]                                                           <L 883>
    var_10 = wp::address(var_M_mulm_rowadr, var_1);
    var_13 = wp::load(var_10, var_M_mulm_rowadr, var_12);
    var_11 = wp::copy(var_13);
    // end = M_mulm_rowadr[dofid + 1]                                                         <L 884>
    var_15 = wp::add(var_1, var_14);
    var_16 = wp::address(var_M_mulm_rowadr, var_15);
    var_19 = wp::load(var_16, var_M_mulm_rowadr, var_18);
    var_17 = wp::copy(var_19);
    // for k in range(start, end):                                                            <L 885>
    var_20 = wp::range(var_11, var_17);
    start_for_1:;
        if (iter_cmp(var_20) == 0) goto end_for_1;
        var_21 = wp::iter_next(var_20);
        // col = M_mulm_col[k]                                                                <L 886>
        var_22 = wp::address(var_M_mulm_col, var_21);
        var_25 = wp::load(var_22, var_M_mulm_col, var_24);
        var_23 = wp::copy(var_25);
        // madr = M_mulm_madr[k]                                                              <L 887>
        var_26 = wp::address(var_M_mulm_madr, var_21);
        var_29 = wp::load(var_26, var_M_mulm_madr, var_28);
        var_27 = wp::copy(var_29);
        // acc += M_in[worldid, madr] * vec[worldid, col]                                     <L 888>
        var_30 = wp::address(var_M_in, var_0, var_27);
        var_31 = wp::address(var_vec, var_0, var_23);
        var_34 = wp::load(var_30, var_M_in, var_33);
        var_36 = wp::load(var_31, var_vec, var_35);
        var_32 = wp::mul(var_34, var_36);
        var_37 = wp::add(var_9, var_32);
        wp::assign(var_9, var_37);
        goto start_for_1;
    end_for_1:;
    // res[worldid, dofid] = acc                                                              <L 890>
    wp::array_store(var_res, var_0, var_1, var_9);
}



template <bool wp_linear_contiguous>
static void mul_m_kernel__locals___mul_m_9c0838e9_cpu_kernel_backward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args_mul_m_kernel__locals___mul_m_9c0838e9 *_wp_args,
    wp_args_mul_m_kernel__locals___mul_m_9c0838e9 *_wp_adj_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_M_mulm_rowadr = _wp_args->M_mulm_rowadr;
    wp::array_t<wp::int32> var_M_mulm_col = _wp_args->M_mulm_col;
    wp::array_t<wp::int32> var_M_mulm_madr = _wp_args->M_mulm_madr;
    wp::array_t<wp::float32> var_M_in = _wp_args->M_in;
    wp::array_t<wp::float32> var_vec = _wp_args->vec;
    wp::array_t<bool> var_skip = _wp_args->skip;
    wp::array_t<wp::float32> var_res = _wp_args->res;
    wp::array_t<wp::int32> adj_M_mulm_rowadr = _wp_adj_args->M_mulm_rowadr;
    wp::array_t<wp::int32> adj_M_mulm_col = _wp_adj_args->M_mulm_col;
    wp::array_t<wp::int32> adj_M_mulm_madr = _wp_adj_args->M_mulm_madr;
    wp::array_t<wp::float32> adj_M_in = _wp_adj_args->M_in;
    wp::array_t<wp::float32> adj_vec = _wp_adj_args->vec;
    wp::array_t<bool> adj_skip = _wp_adj_args->skip;
    wp::array_t<wp::float32> adj_res = _wp_adj_args->res;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    const bool var_2 = true;
    bool* var_3;
    const wp::int32 var_4 = 1;
    bool var_5;
    const wp::int32 var_6 = 1;
    bool var_7;
    const wp::float32 var_8 = 0.0;
    wp::float32 var_9;
    wp::int32* var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    const wp::int32 var_14 = 1;
    wp::int32 var_15;
    wp::int32* var_16;
    wp::int32 var_17;
    const wp::int32 var_18 = 1;
    wp::int32 var_19;
    wp::range_t var_20;
    wp::int32 var_21;
    wp::int32* var_22;
    wp::int32 var_23;
    const wp::int32 var_24 = 1;
    wp::int32 var_25;
    wp::int32* var_26;
    wp::int32 var_27;
    const wp::int32 var_28 = 1;
    wp::int32 var_29;
    wp::float32* var_30;
    wp::float32* var_31;
    wp::float32 var_32;
    const wp::int32 var_33 = 2;
    wp::float32 var_34;
    const wp::int32 var_35 = 2;
    wp::float32 var_36;
    wp::float32 var_37;
    //---------
    // dual vars
    wp::int32 adj_0 = {};
    wp::int32 adj_1 = {};
    bool adj_2 = {};
    bool adj_3 = {};
    wp::int32 adj_4 = {};
    bool adj_5 = {};
    wp::int32 adj_6 = {};
    bool adj_7 = {};
    wp::float32 adj_8 = {};
    wp::float32 adj_9 = {};
    wp::int32 adj_10 = {};
    wp::int32 adj_11 = {};
    wp::int32 adj_12 = {};
    wp::int32 adj_13 = {};
    wp::int32 adj_14 = {};
    wp::int32 adj_15 = {};
    wp::int32 adj_16 = {};
    wp::int32 adj_17 = {};
    wp::int32 adj_18 = {};
    wp::int32 adj_19 = {};
    wp::range_t adj_20 = {};
    wp::int32 adj_21 = {};
    wp::int32 adj_22 = {};
    wp::int32 adj_23 = {};
    wp::int32 adj_24 = {};
    wp::int32 adj_25 = {};
    wp::int32 adj_26 = {};
    wp::int32 adj_27 = {};
    wp::int32 adj_28 = {};
    wp::int32 adj_29 = {};
    wp::float32 adj_30 = {};
    wp::float32 adj_31 = {};
    wp::float32 adj_32 = {};
    wp::int32 adj_33 = {};
    wp::float32 adj_34 = {};
    wp::int32 adj_35 = {};
    wp::float32 adj_36 = {};
    wp::float32 adj_37 = {};
    //---------
    // forward
    // def _mul_m(                                                                            <L 861>
    // worldid, dofid = wp.tid()                                                              <L 875>
    builtin_tid2d(var_0, var_1);
    // if wp.static(check_skip):                                                              <L 877>
    // if skip[worldid]:                                                                      <L 878>
    var_3 = wp::address(var_skip, var_0);
    var_5 = wp::load(var_3, var_skip, var_4);
    if (var_5) {
        // return                                                                             <L 879>
        goto label0;
    }
    var_7 = wp::load(var_3, var_skip, var_6);
    // acc = float(0.0)                                                                       <L 882>
    var_9 = wp::float(var_8);
    // start = M_mulm_rowadr[dofid]                                                           <L 883>
    var_10 = wp::address(var_M_mulm_rowadr, var_1);
    var_13 = wp::load(var_10, var_M_mulm_rowadr, var_12);
    var_11 = wp::copy(var_13);
    // end = M_mulm_rowadr[dofid + 1]                                                         <L 884>
    var_15 = wp::add(var_1, var_14);
    var_16 = wp::address(var_M_mulm_rowadr, var_15);
    var_19 = wp::load(var_16, var_M_mulm_rowadr, var_18);
    var_17 = wp::copy(var_19);
    // for k in range(start, end):                                                            <L 885>
    var_20 = wp::range(var_11, var_17);
    // res[worldid, dofid] = acc                                                              <L 890>
    // wp::array_store(var_res, var_0, var_1, var_9);
    //---------
    // reverse
    wp::adj_array_store(var_res, var_0, var_1, var_9, adj_res, adj_0, adj_1, adj_9);
    // adj: res[worldid, dofid] = acc                                                         <L 890>
    var_20 = wp::iter_reverse(var_20);
    start_for_1:;
        if (iter_cmp(var_20) == 0) goto end_for_1;
        var_21 = wp::iter_next(var_20);
    	adj_22 = {};
    	adj_23 = {};
    	adj_24 = {};
    	adj_25 = {};
    	adj_26 = {};
    	adj_27 = {};
    	adj_28 = {};
    	adj_29 = {};
    	adj_30 = {};
    	adj_31 = {};
    	adj_32 = {};
    	adj_33 = {};
    	adj_34 = {};
    	adj_35 = {};
    	adj_36 = {};
    	adj_37 = {};
        // col = M_mulm_col[k]                                                                <L 886>
        var_22 = wp::address(var_M_mulm_col, var_21);
        var_25 = wp::load(var_22, var_M_mulm_col, var_24);
        var_23 = wp::copy(var_25);
        // madr = M_mulm_madr[k]                                                              <L 887>
        var_26 = wp::address(var_M_mulm_madr, var_21);
        var_29 = wp::load(var_26, var_M_mulm_madr, var_28);
        var_27 = wp::copy(var_29);
        // acc += M_in[worldid, madr] * vec[worldid, col]                                     <L 888>
        var_30 = wp::address(var_M_in, var_0, var_27);
        var_31 = wp::address(var_vec, var_0, var_23);
        var_34 = wp::load(var_30, var_M_in, var_33);
        var_36 = wp::load(var_31, var_vec, var_35);
        var_32 = wp::mul(var_34, var_36);
        var_37 = wp::add(var_9, var_32);
        wp::assign(var_9, var_37);
        wp::adj_assign(var_9, var_37, adj_9, adj_37);
        wp::adj_add(var_9, var_32, adj_9, adj_32, adj_37);
        wp::adj_mul(var_34, var_36, adj_30, adj_31, adj_32);
        wp::adj_address(var_vec, var_0, var_23, adj_vec, adj_0, adj_23, adj_31);
        wp::adj_address(var_M_in, var_0, var_27, adj_M_in, adj_0, adj_27, adj_30);
        // adj: acc += M_in[worldid, madr] * vec[worldid, col]                                <L 888>
        wp::adj_copy(var_29, adj_26, adj_27);
        wp::adj_address(var_M_mulm_madr, var_21, adj_M_mulm_madr, adj_21, adj_26);
        // adj: madr = M_mulm_madr[k]                                                         <L 887>
        wp::adj_copy(var_25, adj_22, adj_23);
        wp::adj_address(var_M_mulm_col, var_21, adj_M_mulm_col, adj_21, adj_22);
        // adj: col = M_mulm_col[k]                                                           <L 886>
    	goto start_for_1;
    end_for_1:;
    // adj: for k in range(start, end):                                                       <L 885>
    wp::adj_copy(var_19, adj_16, adj_17);
    wp::adj_address(var_M_mulm_rowadr, var_15, adj_M_mulm_rowadr, adj_15, adj_16);
    wp::adj_add(var_1, var_14, adj_1, adj_14, adj_15);
    // adj: end = M_mulm_rowadr[dofid + 1]                                                    <L 884>
    wp::adj_copy(var_13, adj_10, adj_11);
    wp::adj_address(var_M_mulm_rowadr, var_1, adj_M_mulm_rowadr, adj_1, adj_10);
    // adj: start = M_mulm_rowadr[dofid]                                                      <L 883>
    wp::adj_float(var_8, adj_8, adj_9);
    // adj: acc = float(0.0)                                                                  <L 882>
    if (var_7) {
        label0:;
        // adj: return                                                                        <L 879>
    }
    wp::adj_address(var_skip, var_0, adj_skip, adj_0, adj_3);
    // adj: if skip[worldid]:                                                                 <L 878>
    // adj: if wp.static(check_skip):                                                         <L 877>
    // adj: worldid, dofid = wp.tid()                                                         <L 875>
    // adj: def _mul_m(                                                                       <L 861>
    return;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void mul_m_kernel__locals___mul_m_9c0838e9_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args_mul_m_kernel__locals___mul_m_9c0838e9 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            mul_m_kernel__locals___mul_m_9c0838e9_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            mul_m_kernel__locals___mul_m_9c0838e9_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void mul_m_kernel__locals___mul_m_9c0838e9_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args_mul_m_kernel__locals___mul_m_9c0838e9 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    mul_m_kernel__locals___mul_m_9c0838e9_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void mul_m_kernel__locals___mul_m_9c0838e9_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args_mul_m_kernel__locals___mul_m_9c0838e9 *_wp_args)
{
    mul_m_kernel__locals___mul_m_9c0838e9_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void mul_m_kernel__locals___mul_m_9c0838e9_cpu_backward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args_mul_m_kernel__locals___mul_m_9c0838e9 *_wp_args,
    wp_args_mul_m_kernel__locals___mul_m_9c0838e9 *_wp_adj_args)
{
    // Hoist both primal and adjoint descriptors out of the task loop.
    const auto bounds = *dim;
    auto args = *_wp_args;
    auto adj_args = *_wp_adj_args;
    if constexpr (wp_linear_contiguous)
    {
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            mul_m_kernel__locals___mul_m_9c0838e9_cpu_kernel_backward<wp_linear_contiguous>(
                bounds, (size_t)task_index, &args, &adj_args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            mul_m_kernel__locals___mul_m_9c0838e9_cpu_kernel_backward<wp_linear_contiguous>(
                bounds, task_index, &args, &adj_args);
        }
    }
}

static WP_FORCEINLINE void mul_m_kernel__locals___mul_m_9c0838e9_cpu_backward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args_mul_m_kernel__locals___mul_m_9c0838e9 *_wp_args,
    wp_args_mul_m_kernel__locals___mul_m_9c0838e9 *_wp_adj_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    mul_m_kernel__locals___mul_m_9c0838e9_cpu_backward_tasks<false>(dim, _wp_args, _wp_adj_args);
}

extern "C" {

WP_API void mul_m_kernel__locals___mul_m_9c0838e9_cpu_backward(
    wp::launch_bounds_t<2> *dim,
    wp_args_mul_m_kernel__locals___mul_m_9c0838e9 *_wp_args,
    wp_args_mul_m_kernel__locals___mul_m_9c0838e9 *_wp_adj_args)
{
    mul_m_kernel__locals___mul_m_9c0838e9_cpu_backward_dispatch(dim, _wp_args, _wp_adj_args);
}

} // extern C

