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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:2727
static wp::float32 _state_check_0(
    wp::float32 var_D,
    wp::int32 var_state)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 1;
    bool var_1;
    const wp::float32 var_2 = 0.0;
    //---------
    // forward
    // def _state_check(D: float, state: int) -> float:                                       <L 2728>
    // if state == types.ConstraintState.QUADRATIC.value:                                     <L 2729>
    var_1 = (var_state == var_0);
    if (var_1) {
        // return D                                                                           <L 2730>
        return var_D;
    }
    else {
        // return 0.0                                                                         <L 2732>
        return var_2;
    }
    return {};
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:2735
static wp::float32 _active_check_0(
    wp::int32 var_tid,
    wp::int32 var_threshold)
{
    //---------
    // primal vars
    bool var_0;
    const wp::float32 var_1 = 0.0;
    const wp::float32 var_2 = 1.0;
    //---------
    // forward
    // def _active_check(tid: int, threshold: int) -> float:                                  <L 2736>
    // if tid >= threshold:                                                                   <L 2737>
    var_0 = (var_tid >= var_threshold);
    if (var_0) {
        // return 0.0                                                                         <L 2738>
        return var_1;
    }
    else {
        // return 1.0                                                                         <L 2740>
        return var_2;
    }
    return {};
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:2727
static void adj__state_check_0(
    wp::float32 var_D,
    wp::int32 var_state,
    wp::float32 & adj_D,
    wp::int32 & adj_state,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:2735
static void adj__active_check_0(
    wp::int32 var_tid,
    wp::int32 var_threshold,
    wp::int32 & adj_tid,
    wp::int32 & adj_threshold,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args__update_gradient_JTDAJ_dense_tiled__locals__kernel_ec0005fe {
    wp::array_t<wp::int32> M_colind;
    wp::array_t<wp::int32> M_hinit_i;
    wp::array_t<wp::int32> nefc_in;
    wp::array_t<wp::float32> M_in;
    wp::array_t<wp::float32> efc_J_in;
    wp::array_t<wp::float32> efc_D_in;
    wp::array_t<wp::int32> efc_state_in;
    wp::array_t<bool> ctx_done_in;
    wp::array_t<wp::float32> ctx_h_out;
};


template <bool wp_linear_contiguous>
static void _update_gradient_JTDAJ_dense_tiled__locals__kernel_ec0005fe_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__update_gradient_JTDAJ_dense_tiled__locals__kernel_ec0005fe *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_M_colind = _wp_args->M_colind;
    wp::array_t<wp::int32> var_M_hinit_i = _wp_args->M_hinit_i;
    wp::array_t<wp::int32> var_nefc_in = _wp_args->nefc_in;
    wp::array_t<wp::float32> var_M_in = _wp_args->M_in;
    wp::array_t<wp::float32> var_efc_J_in = _wp_args->efc_J_in;
    wp::array_t<wp::float32> var_efc_D_in = _wp_args->efc_D_in;
    wp::array_t<wp::int32> var_efc_state_in = _wp_args->efc_state_in;
    wp::array_t<bool> var_ctx_done_in = _wp_args->ctx_done_in;
    wp::array_t<wp::float32> var_ctx_h_out = _wp_args->ctx_h_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    bool* var_2;
    const wp::int32 var_3 = 1;
    bool var_4;
    const wp::int32 var_5 = 1;
    bool var_6;
    wp::int32* var_7;
    wp::int32 var_8;
    const wp::int32 var_9 = 1;
    wp::int32 var_10;
    const wp::int32 var_11 = 256;
    wp::tuple_t<wp::int32> var_12;
    const wp::str var_13 = "shared";
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<256>, wp::tile_stride_t<1>>, true> var_14 = wp::tile_alloc_empty<wp::float32,wp::tile_shape_t<256>,wp::tile_stride_t<1>,false>();
    wp::int32 var_15;
    const wp::int32 var_16 = 81;
    wp::int32 var_17;
    const wp::int32 var_18 = 1;
    wp::int32 var_19;
    wp::int32 var_20;
    wp::range_t var_21;
    wp::int32 var_22;
    wp::int32 var_23;
    wp::int32 var_24;
    bool var_25;
    const wp::int32 var_26 = 0;
    wp::int32 var_27;
    wp::int32* var_28;
    const wp::int32 var_29 = 16;
    wp::int32 var_30;
    const wp::int32 var_31 = 1;
    wp::int32 var_32;
    wp::int32* var_33;
    wp::int32 var_34;
    const wp::int32 var_35 = 1;
    wp::int32 var_36;
    wp::float32* var_37;
    const wp::int32 var_38 = 2;
    wp::float32 var_39;
    wp::tuple_t<wp::int32, wp::int32> var_40;
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<16,16>, wp::tile_stride_t<16,1>>, false> var_41 = nullptr;
    const wp::int32 var_42 = 0;
    const wp::int32 var_43 = 200;
    const wp::int32 var_44 = 16;
    wp::range_t var_45;
    wp::int32 var_46;
    bool var_47;
    wp::array_t<wp::float32> var_48;
    const wp::int32 var_49 = 16;
    wp::tuple_t<wp::int32, wp::int32> var_50;
    const wp::int32 var_51 = 0;
    wp::tuple_t<wp::int32, wp::int32> var_52;
    const bool var_53 = false;
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<16,16>, wp::tile_stride_t<16,1>>, true> var_54 = wp::tile_alloc_empty<wp::float32,wp::tile_shape_t<16,16>,wp::tile_stride_t<16,1>,false>();
    const wp::int32 var_55 = 0;
    wp::array_t<wp::float32> var_56;
    const bool var_57 = false;
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<16>>> var_58 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<16>>>{};
    wp::array_t<wp::int32> var_59;
    const bool var_60 = false;
    wp::tile_register_t<wp::int32,wp::tile_layout_register_t<wp::tile_shape_t<16>>> var_61 = wp::tile_register_t<wp::int32,wp::tile_layout_register_t<wp::tile_shape_t<16>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<16>>> var_62 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<16>>>{};
    wp::tile_register_t<wp::int32,wp::tile_layout_register_t<wp::tile_shape_t<16>>> var_63 = wp::tile_register_t<wp::int32,wp::tile_layout_register_t<wp::tile_shape_t<16>>>{};
    const wp::int32 var_64 = 0;
    const wp::int32 var_65 = 1;
    wp::tile_register_t<wp::int32,wp::tile_layout_register_t<wp::tile_shape_t<16>>> var_66 = wp::tile_register_t<wp::int32,wp::tile_layout_register_t<wp::tile_shape_t<16>>>{};
    wp::int32 var_67;
    wp::tile_register_t<wp::int32,wp::tile_layout_register_t<wp::tile_shape_t<16>>> var_68 = wp::tile_register_t<wp::int32,wp::tile_layout_register_t<wp::tile_shape_t<16>>>{};
    wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<16>>> var_69 = wp::tile_register_t<wp::float32,wp::tile_layout_register_t<wp::tile_shape_t<16>>>{};
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<16>, wp::tile_stride_t<1>>, true> var_70 = wp::tile_alloc_empty<wp::float32,wp::tile_shape_t<16>,wp::tile_stride_t<1>,false>();
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<16,16>, wp::tile_stride_t<1,16>>, false> var_71 = nullptr;
    wp::tuple_t<wp::int32, wp::int32> var_72;
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<16,16>, wp::tile_stride_t<0,1>>, false> var_73 = nullptr;
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<16,16>, wp::tile_stride_t<16,1>>, true> var_74 = wp::tile_alloc_empty<wp::float32,wp::tile_shape_t<16,16>,wp::tile_stride_t<16,1>,false>();
    wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<16,16>, wp::tile_stride_t<16,1>>, true> var_75 = wp::tile_alloc_empty<wp::float32,wp::tile_shape_t<16,16>,wp::tile_stride_t<16,1>,false>();
    const wp::int32 var_76 = 0;
    const wp::int32 var_77 = 0;
    const wp::int32 var_78 = 0;
    const wp::float32 var_79 = 1.0;
    const wp::float32 var_80 = 0.0;
    wp::array_t<wp::float32> var_81;
    const bool var_82 = false;
    const wp::int32 var_83 = 0;
    const wp::int32 var_84 = 0;
    //---------
    // forward
    // def kernel(                                                                            <L 2814>
    // worldid, rank = wp.tid()                                                               <L 2829>
    builtin_tid2d(var_0, var_1);
    // if ctx_done_in[worldid]:                                                               <L 2831>
    var_2 = wp::address(var_ctx_done_in, var_0);
    var_4 = wp::load(var_2, var_ctx_done_in, var_3);
    if (var_4) {
        // return                                                                             <L 2832>
        return;
    }
    var_6 = wp::load(var_2, var_ctx_done_in, var_5);
    // nefc = nefc_in[worldid]                                                                <L 2834>
    var_7 = wp::address(var_nefc_in, var_0);
    var_10 = wp::load(var_7, var_nefc_in, var_9);
    var_8 = wp::copy(var_10);
    // m_tile = wp.tile_zeros(shape=(wp.static(nv_pad * nv_pad),), dtype=float, storage="shared")       <L 2839>
    var_12 = wp::tuple(var_11);
    var_14 = wp::tile_zeros<float, 256>();
    // lanes = wp.block_dim()                                                                 <L 2843>
    var_15 = builtin_block_dim();
    // iters = (nC + lanes - 1) // lanes                                                      <L 2844>
    var_17 = wp::add(var_16, var_15);
    var_19 = wp::sub(var_17, var_18);
    var_20 = wp::floordiv(var_19, var_15);
    // for it in range(iters):                                                                <L 2845>
    var_21 = wp::range(var_20);
    start_for_1:;
        if (iter_cmp(var_21) == 0) goto end_for_1;
        var_22 = wp::iter_next(var_21);
        // e = it * lanes + rank                                                              <L 2846>
        var_23 = wp::mul(var_22, var_15);
        var_24 = wp::add(var_23, var_1);
        // enable = e < nC                                                                    <L 2847>
        var_25 = (var_24 < var_16);
        // ec = wp.where(enable, e, 0)                                                        <L 2848>
        var_27 = wp::where(var_25, var_24, var_26);
        // pos = M_colind[ec] * nv_pad + M_hinit_i[ec]                                        <L 2849>
        var_28 = wp::address(var_M_colind, var_27);
        var_32 = wp::load(var_28, var_M_colind, var_31);
        var_30 = wp::mul(var_32, var_29);
        var_33 = wp::address(var_M_hinit_i, var_27);
        var_36 = wp::load(var_33, var_M_hinit_i, var_35);
        var_34 = wp::add(var_30, var_36);
        // wp.tile_scatter_masked(m_tile, pos, M_in[worldid, ec], enable)                     <L 2850>
        var_37 = wp::address(var_M_in, var_0, var_27);
        var_39 = wp::load(var_37, var_M_in, var_38);
        wp::tile_scatter_masked(var_14, var_34, var_39, var_25);
        goto start_for_1;
    end_for_1:;
    // sum_val = wp.tile_reshape(m_tile, (nv_pad, nv_pad))                                    <L 2851>
    var_40 = wp::tuple(var_29, var_29);
    var_41 = wp::tile_reshape<wp::tile_shared_t<wp::float32,wp::tile_layout_strided_t<wp::tile_shape_t<16,16>, wp::tile_stride_t<16,1>>, false>>(var_14);
    // for k in range(0, njmax, TILE_SIZE_K):                                                 <L 2854>
    var_45 = wp::range(var_42, var_43, var_44);
    start_for_3:;
        if (iter_cmp(var_45) == 0) goto end_for_3;
        var_46 = wp::iter_next(var_45);
        // if k >= nefc:                                                                      <L 2855>
        var_47 = (var_46 >= var_8);
        if (var_47) {
            // break                                                                          <L 2856>
            goto end_for_3;
        }
        // J_kj = wp.tile_load(efc_J_in[worldid], shape=(TILE_SIZE_K, nv_pad), offset=(k, 0), bounds_check=False)       <L 2861>
        var_48 = wp::view(var_efc_J_in, var_0);
        var_50 = wp::tuple(var_49, var_29);
        var_52 = wp::tuple(var_46, var_51);
        var_54 = wp::tile_load<wp::float32, false, false, 16, 16>(var_48, var_46, var_55);
        // D_k = wp.tile_load(efc_D_in[worldid], shape=TILE_SIZE_K, offset=k, bounds_check=False)       <L 2864>
        var_56 = wp::view(var_efc_D_in, var_0);
        var_58 = wp::tile_load<wp::float32, false, false, 16>(var_56, var_46);
        // state = wp.tile_load(efc_state_in[worldid], shape=TILE_SIZE_K, offset=k, bounds_check=False)       <L 2865>
        var_59 = wp::view(var_efc_state_in, var_0);
        var_61 = wp::tile_load<wp::int32, false, false, 16>(var_59, var_46);
        // D_k = wp.tile_map(_state_check, D_k, state)                                        <L 2867>
        var_62 = wp::tile_binary_map(_state_check_0, var_58, var_61);
        // tid_tile = wp.tile_arange(TILE_SIZE_K, dtype=int)                                  <L 2870>
        var_63 = wp::tile_arange<wp::int32, 16>(var_64, var_49, var_65);
        // threshold_tile = wp.tile_ones(shape=TILE_SIZE_K, dtype=int) * (nefc - k)           <L 2871>
        var_66 = wp::tile_ones<int, 16>();
        var_67 = wp::sub(var_8, var_46);
        var_68 = wp::tile_mul(var_66, var_67);
        // active_tile = wp.tile_map(_active_check, tid_tile, threshold_tile)                 <L 2873>
        var_69 = wp::tile_binary_map(_active_check_0, var_63, var_68);
        // D_k = wp.tile_map(wp.mul, active_tile, D_k)                                        <L 2874>
        var_70 = wp::tile_binary_map(wp::mul, var_69, var_62);
        // J_ki = wp.tile_map(wp.mul, wp.tile_transpose(J_kj), wp.tile_broadcast(D_k, shape=(nv_pad, TILE_SIZE_K)))       <L 2876>
        var_71 = wp::tile_transpose(var_54);
        var_72 = wp::tuple(var_29, var_49);
        var_73 = wp::tile_broadcast<16, 16, 0, 1>(var_70);
        var_74 = wp::tile_binary_map(wp::mul, var_71, var_73);
        // sum_val += wp.tile_matmul(J_ki, J_kj)                                              <L 2878>
        var_75 = wp::tile_matmul(var_76, var_77, var_78, var_74, var_54, var_75, var_79, var_80);
        wp::tile_add_inplace(var_41, var_75);
        goto start_for_3;
    end_for_3:;
    // wp.tile_store(ctx_h_out[worldid], sum_val, bounds_check=False)                         <L 2880>
    var_81 = wp::view(var_ctx_h_out, var_0);
    wp::tile_store<wp::float32, false, false>(var_81, var_83, var_84, var_41);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _update_gradient_JTDAJ_dense_tiled__locals__kernel_ec0005fe_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_gradient_JTDAJ_dense_tiled__locals__kernel_ec0005fe *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _update_gradient_JTDAJ_dense_tiled__locals__kernel_ec0005fe_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _update_gradient_JTDAJ_dense_tiled__locals__kernel_ec0005fe_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _update_gradient_JTDAJ_dense_tiled__locals__kernel_ec0005fe_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_gradient_JTDAJ_dense_tiled__locals__kernel_ec0005fe *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _update_gradient_JTDAJ_dense_tiled__locals__kernel_ec0005fe_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _update_gradient_JTDAJ_dense_tiled__locals__kernel_ec0005fe_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_gradient_JTDAJ_dense_tiled__locals__kernel_ec0005fe *_wp_args)
{
    _update_gradient_JTDAJ_dense_tiled__locals__kernel_ec0005fe_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

