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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:225
static bool rod_has_twist_0(
    wp::array_t<bool> var_flex_rod_has_twist,
    wp::int32 var_f)
{
    //---------
    // primal vars
    bool* var_0;
    bool var_1;
    const wp::int32 var_2 = 1;
    bool var_3;
    //---------
    // forward
    // def rod_has_twist(                                                                     <L 226>
    // return bool(flex_rod_has_twist[f])                                                     <L 233>
    var_0 = wp::address(var_flex_rod_has_twist, var_f);
    var_3 = wp::load(var_0, var_flex_rod_has_twist, var_2);
    var_1 = bool(var_3);
    return var_1;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:0
static wp::float32 safe_div_0(
    wp::float32 var_x,
    wp::float32 var_y)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.0;
    bool var_1;
    const wp::float32 var_2 = 1e-15;
    const wp::float32 var_3 = 1e-15;
    wp::float32 var_4;
    wp::float32 var_5;
    //---------
    // forward
    // def safe_div(x: Any, y: Any) -> Any:                                                   <L 1>
    // return x / wp.where(y != 0.0, y, types.MJ_MINVAL)                                      <L 2>
    var_1 = (var_y != var_0);
    var_4 = wp::where(var_1, var_y, var_3);
    var_5 = wp::div(var_x, var_4);
    return var_5;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:225
static void adj_rod_has_twist_0(
    wp::array_t<bool> var_flex_rod_has_twist,
    wp::int32 var_f,
    wp::array_t<bool> & adj_flex_rod_has_twist,
    wp::int32 & adj_f,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/math.py:0
static void adj_safe_div_0(
    wp::float32 var_x,
    wp::float32 var_y,
    wp::float32 & adj_x,
    wp::float32 & adj_y,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args__gather_J_sparse_0dd96708 {
    wp::array_t<wp::int32> nefc_in;
    wp::array_t<wp::int32> dof_cdof_in;
    wp::array_t<wp::int32> J_rownnz_in;
    wp::array_t<wp::int32> J_rowadr_in;
    wp::array_t<wp::int32> J_colind_in;
    wp::array_t<wp::float32> J_in;
    wp::array_t<wp::float32> J_c_out;
};


template <bool wp_linear_contiguous>
static void _gather_J_sparse_0dd96708_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__gather_J_sparse_0dd96708 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_nefc_in = _wp_args->nefc_in;
    wp::array_t<wp::int32> var_dof_cdof_in = _wp_args->dof_cdof_in;
    wp::array_t<wp::int32> var_J_rownnz_in = _wp_args->J_rownnz_in;
    wp::array_t<wp::int32> var_J_rowadr_in = _wp_args->J_rowadr_in;
    wp::array_t<wp::int32> var_J_colind_in = _wp_args->J_colind_in;
    wp::array_t<wp::float32> var_J_in = _wp_args->J_in;
    wp::array_t<wp::float32> var_J_c_out = _wp_args->J_c_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    bool var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::int32* var_6;
    wp::int32 var_7;
    const wp::int32 var_8 = 2;
    wp::int32 var_9;
    wp::int32* var_10;
    wp::range_t var_11;
    const wp::int32 var_12 = 2;
    wp::int32 var_13;
    wp::int32 var_14;
    wp::int32 var_15;
    const wp::int32 var_16 = 0;
    wp::int32* var_17;
    const wp::int32 var_18 = 3;
    wp::int32 var_19;
    wp::int32* var_20;
    wp::int32 var_21;
    const wp::int32 var_22 = 2;
    wp::int32 var_23;
    const wp::int32 var_24 = 0;
    bool var_25;
    const wp::int32 var_26 = 0;
    wp::float32* var_27;
    wp::float32 var_28;
    const wp::int32 var_29 = 3;
    wp::float32 var_30;
    //---------
    // forward
    // def _gather_J_sparse(                                                                  <L 4960>
    // worldid, efcid = wp.tid()                                                              <L 4972>
    builtin_tid2d(var_0, var_1);
    // if efcid >= nefc_in[worldid]:                                                          <L 4973>
    var_2 = wp::address(var_nefc_in, var_0);
    var_5 = wp::load(var_2, var_nefc_in, var_4);
    var_3 = (var_1 >= var_5);
    if (var_3) {
        // return                                                                             <L 4974>
        return;
    }
    // rowadr = J_rowadr_in[worldid, efcid]                                                   <L 4975>
    var_6 = wp::address(var_J_rowadr_in, var_0, var_1);
    var_9 = wp::load(var_6, var_J_rowadr_in, var_8);
    var_7 = wp::copy(var_9);
    // for k in range(J_rownnz_in[worldid, efcid]):                                           <L 4976>
    var_10 = wp::address(var_J_rownnz_in, var_0, var_1);
    var_13 = wp::load(var_10, var_J_rownnz_in, var_12);
    var_11 = wp::range(var_13);
    start_for_1:;
        if (iter_cmp(var_11) == 0) goto end_for_1;
        var_14 = wp::iter_next(var_11);
        // adr = rowadr + k                                                                   <L 4977>
        var_15 = wp::add(var_7, var_14);
        // cj = dof_cdof_in[worldid, J_colind_in[worldid, 0, adr]]                            <L 4978>
        var_17 = wp::address(var_J_colind_in, var_0, var_16, var_15);
        var_19 = wp::load(var_17, var_J_colind_in, var_18);
        var_20 = wp::address(var_dof_cdof_in, var_0, var_19);
        var_23 = wp::load(var_20, var_dof_cdof_in, var_22);
        var_21 = wp::copy(var_23);
        // if cj >= 0:                                                                        <L 4979>
        var_25 = (var_21 >= var_24);
        if (var_25) {
            // J_c_out[worldid, efcid, cj] = J_in[worldid, 0, adr]                            <L 4980>
            var_27 = wp::address(var_J_in, var_0, var_26, var_15);
            var_30 = wp::load(var_27, var_J_in, var_29);
            var_28 = wp::copy(var_30);
            wp::array_store(var_J_c_out, var_0, var_1, var_21, var_28);
        }
        goto start_for_1;
    end_for_1:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _gather_J_sparse_0dd96708_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_J_sparse_0dd96708 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _gather_J_sparse_0dd96708_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _gather_J_sparse_0dd96708_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _gather_J_sparse_0dd96708_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_J_sparse_0dd96708 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _gather_J_sparse_0dd96708_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _gather_J_sparse_0dd96708_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_J_sparse_0dd96708 *_wp_args)
{
    _gather_J_sparse_0dd96708_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__inertia_scale_10bd1517 {
    wp::int32 nv;
    wp::array_t<wp::int32> M_rownnz;
    wp::array_t<wp::int32> M_rowadr;
    wp::array_t<wp::float32> M_in;
    wp::array_t<wp::float32> inertia_scale_out;
};


template <bool wp_linear_contiguous>
static void _inertia_scale_10bd1517_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__inertia_scale_10bd1517 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_nv = _wp_args->nv;
    wp::array_t<wp::int32> var_M_rownnz = _wp_args->M_rownnz;
    wp::array_t<wp::int32> var_M_rowadr = _wp_args->M_rowadr;
    wp::array_t<wp::float32> var_M_in = _wp_args->M_in;
    wp::array_t<wp::float32> var_inertia_scale_out = _wp_args->inertia_scale_out;
    //---------
    // primal vars
    wp::int32 var_0;
    const wp::float32 var_1 = 0.0;
    wp::float32 var_2;
    wp::range_t var_3;
    wp::int32 var_4;
    wp::int32* var_5;
    wp::int32* var_6;
    wp::int32 var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    const wp::int32 var_10 = 1;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    wp::float32* var_14;
    wp::float32 var_15;
    const wp::int32 var_16 = 2;
    wp::float32 var_17;
    const wp::float32 var_18 = 1.0;
    const wp::float32 var_19 = 1e-15;
    const wp::float32 var_20 = 1e-15;
    wp::float32 var_21;
    wp::float32 var_22;
    //---------
    // forward
    // def _inertia_scale(                                                                    <L 189>
    // worldid = wp.tid()                                                                     <L 200>
    var_0 = builtin_tid1d();
    // trace = float(0.0)                                                                     <L 201>
    var_2 = wp::float(var_1);
    // for i in range(nv):                                                                    <L 202>
    var_3 = wp::range(var_nv);
    start_for_0:;
        if (iter_cmp(var_3) == 0) goto end_for_0;
        var_4 = wp::iter_next(var_3);
        // trace += M_in[worldid, M_rowadr[i] + M_rownnz[i] - 1]                              <L 203>
        var_5 = wp::address(var_M_rowadr, var_4);
        var_6 = wp::address(var_M_rownnz, var_4);
        var_9 = wp::load(var_5, var_M_rowadr, var_8);
        var_11 = wp::load(var_6, var_M_rownnz, var_10);
        var_7 = wp::add(var_9, var_11);
        var_13 = wp::sub(var_7, var_12);
        var_14 = wp::address(var_M_in, var_0, var_13);
        var_17 = wp::load(var_14, var_M_in, var_16);
        var_15 = wp::add(var_2, var_17);
        wp::assign(var_2, var_15);
        goto start_for_0;
    end_for_0:;
    // inertia_scale_out[worldid] = 1.0 / wp.max(types.MJ_MINVAL, trace)                      <L 204>
    var_21 = wp::max(var_20, var_2);
    var_22 = wp::div(var_18, var_21);
    wp::array_store(var_inertia_scale_out, var_0, var_22);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _inertia_scale_10bd1517_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__inertia_scale_10bd1517 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _inertia_scale_10bd1517_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _inertia_scale_10bd1517_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _inertia_scale_10bd1517_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__inertia_scale_10bd1517 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _inertia_scale_10bd1517_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _inertia_scale_10bd1517_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__inertia_scale_10bd1517 *_wp_args)
{
    _inertia_scale_10bd1517_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__zero_change_counters_1e273adc {
    wp::array_t<wp::int32> quad_changed_count_out;
    wp::array_t<wp::int32> state_changed_count_out;
};


template <bool wp_linear_contiguous>
static void _zero_change_counters_1e273adc_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__zero_change_counters_1e273adc *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args__zero_change_counters_1e273adc wp_contiguous_args;
    if constexpr (wp_linear_contiguous)
    {
        wp_contiguous_args = *_wp_args;
        wp_contiguous_args.quad_changed_count_out.strides[0] = sizeof(wp::int32);
        wp_contiguous_args.state_changed_count_out.strides[0] = sizeof(wp::int32);
        _wp_args = &wp_contiguous_args;
    }
    //---------
    // argument vars
    wp::array_t<wp::int32> var_quad_changed_count_out = _wp_args->quad_changed_count_out;
    wp::array_t<wp::int32> var_state_changed_count_out = _wp_args->state_changed_count_out;
    //---------
    // primal vars
    wp::int32 var_0;
    const wp::int32 var_1 = 0;
    const wp::int32 var_2 = 0;
    //---------
    // forward
    // def _zero_change_counters(                                                             <L 4441>
    // worldid = wp.tid()                                                                     <L 4446>
    var_0 = builtin_tid1d();
    // quad_changed_count_out[worldid] = 0                                                    <L 4447>
    wp::array_store(var_quad_changed_count_out, var_0, var_1);
    // state_changed_count_out[worldid] = 0                                                   <L 4448>
    wp::array_store(var_state_changed_count_out, var_0, var_2);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _zero_change_counters_1e273adc_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__zero_change_counters_1e273adc *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _zero_change_counters_1e273adc_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _zero_change_counters_1e273adc_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _zero_change_counters_1e273adc_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__zero_change_counters_1e273adc *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && dim->size <= 0x7fffffff
        && ((_wp_args->quad_changed_count_out.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->state_changed_count_out.strides[0] == (int)sizeof(wp::int32)));
    if (wp_linear_contiguous)
        _zero_change_counters_1e273adc_cpu_forward_tasks<true>(dim, _wp_args);
    else
        _zero_change_counters_1e273adc_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _zero_change_counters_1e273adc_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__zero_change_counters_1e273adc *_wp_args)
{
    _zero_change_counters_1e273adc_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__add_qfrc_smooth_eff_2a65403f {
    wp::int32 opt_enableflags;
    wp::array_t<wp::int32> dof_treeid;
    wp::array_t<wp::int32> tree_awake_in;
    wp::array_t<wp::float32> qfrc_smooth_in;
    wp::array_t<wp::float32> efm_c_in;
    wp::array_t<wp::float32> efm_ca_in;
    wp::array_t<wp::float32> qfrc_smooth_eff_out;
};


template <bool wp_linear_contiguous>
static void _add_qfrc_smooth_eff_2a65403f_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__add_qfrc_smooth_eff_2a65403f *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_opt_enableflags = _wp_args->opt_enableflags;
    wp::array_t<wp::int32> var_dof_treeid = _wp_args->dof_treeid;
    wp::array_t<wp::int32> var_tree_awake_in = _wp_args->tree_awake_in;
    wp::array_t<wp::float32> var_qfrc_smooth_in = _wp_args->qfrc_smooth_in;
    wp::array_t<wp::float32> var_efm_c_in = _wp_args->efm_c_in;
    wp::array_t<wp::float32> var_efm_ca_in = _wp_args->efm_ca_in;
    wp::array_t<wp::float32> var_qfrc_smooth_eff_out = _wp_args->qfrc_smooth_eff_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    bool var_2;
    const wp::int32 var_3 = 16;
    wp::int32 var_4;
    wp::int32* var_5;
    const wp::int32 var_6 = 1;
    wp::int32 var_7;
    wp::int32* var_8;
    const wp::int32 var_9 = 0;
    bool var_10;
    const wp::int32 var_11 = 2;
    wp::int32 var_12;
    const wp::float32 var_13 = 0.0;
    wp::float32* var_14;
    wp::float32* var_15;
    wp::float32 var_16;
    const wp::int32 var_17 = 2;
    wp::float32 var_18;
    const wp::int32 var_19 = 2;
    wp::float32 var_20;
    wp::float32* var_21;
    wp::float32 var_22;
    const wp::int32 var_23 = 2;
    wp::float32 var_24;
    //---------
    // forward
    // def _add_qfrc_smooth_eff(                                                              <L 169>
    // worldid, dofid = wp.tid()                                                              <L 181>
    builtin_tid2d(var_0, var_1);
    // if (opt_enableflags & types.EnableBit.SLEEP) and tree_awake_in[worldid, dof_treeid[dofid]] == 0:       <L 182>
    var_4 = wp::bit_and(var_opt_enableflags, var_3);
    var_2 = var_4;
    if (var_2) {
        var_5 = wp::address(var_dof_treeid, var_1);
        var_7 = wp::load(var_5, var_dof_treeid, var_6);
        var_8 = wp::address(var_tree_awake_in, var_0, var_7);
        var_12 = wp::load(var_8, var_tree_awake_in, var_11);
        var_10 = (var_12 == var_9);
        var_2 = var_2 && var_10;
    }
    if (var_2) {
        // qfrc_smooth_eff_out[worldid, dofid] = 0.0                                          <L 183>
        wp::array_store(var_qfrc_smooth_eff_out, var_0, var_1, var_13);
        // return                                                                             <L 184>
        return;
    }
    // qfrc_smooth_eff_out[worldid, dofid] = qfrc_smooth_in[worldid, dofid] + efm_c_in[worldid, dofid] + efm_ca_in[worldid, dofid]       <L 185>
    var_14 = wp::address(var_qfrc_smooth_in, var_0, var_1);
    var_15 = wp::address(var_efm_c_in, var_0, var_1);
    var_18 = wp::load(var_14, var_qfrc_smooth_in, var_17);
    var_20 = wp::load(var_15, var_efm_c_in, var_19);
    var_16 = wp::add(var_18, var_20);
    var_21 = wp::address(var_efm_ca_in, var_0, var_1);
    var_24 = wp::load(var_21, var_efm_ca_in, var_23);
    var_22 = wp::add(var_16, var_24);
    wp::array_store(var_qfrc_smooth_eff_out, var_0, var_1, var_22);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _add_qfrc_smooth_eff_2a65403f_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__add_qfrc_smooth_eff_2a65403f *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _add_qfrc_smooth_eff_2a65403f_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _add_qfrc_smooth_eff_2a65403f_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _add_qfrc_smooth_eff_2a65403f_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__add_qfrc_smooth_eff_2a65403f *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _add_qfrc_smooth_eff_2a65403f_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _add_qfrc_smooth_eff_2a65403f_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__add_qfrc_smooth_eff_2a65403f *_wp_args)
{
    _add_qfrc_smooth_eff_2a65403f_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__solve_init_efc_332d2fcc {
    wp::array_t<wp::int32> solver_niter_out;
    wp::array_t<wp::float32> ctx_search_dot_out;
    wp::array_t<bool> ctx_done_out;
};


template <bool wp_linear_contiguous>
static void _solve_init_efc_332d2fcc_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__solve_init_efc_332d2fcc *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args__solve_init_efc_332d2fcc wp_contiguous_args;
    if constexpr (wp_linear_contiguous)
    {
        wp_contiguous_args = *_wp_args;
        wp_contiguous_args.solver_niter_out.strides[0] = sizeof(wp::int32);
        wp_contiguous_args.ctx_search_dot_out.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.ctx_done_out.strides[0] = sizeof(bool);
        _wp_args = &wp_contiguous_args;
    }
    //---------
    // argument vars
    wp::array_t<wp::int32> var_solver_niter_out = _wp_args->solver_niter_out;
    wp::array_t<wp::float32> var_ctx_search_dot_out = _wp_args->ctx_search_dot_out;
    wp::array_t<bool> var_ctx_done_out = _wp_args->ctx_done_out;
    //---------
    // primal vars
    wp::int32 var_0;
    const wp::int32 var_1 = 0;
    const bool var_2 = false;
    const wp::float32 var_3 = 0.0;
    //---------
    // forward
    // def _solve_init_efc(                                                                   <L 1760>
    // worldid = wp.tid()                                                                     <L 1767>
    var_0 = builtin_tid1d();
    // solver_niter_out[worldid] = 0                                                          <L 1768>
    wp::array_store(var_solver_niter_out, var_0, var_1);
    // ctx_done_out[worldid] = False                                                          <L 1769>
    wp::array_store(var_ctx_done_out, var_0, var_2);
    // ctx_search_dot_out[worldid] = 0.0                                                      <L 1770>
    wp::array_store(var_ctx_search_dot_out, var_0, var_3);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _solve_init_efc_332d2fcc_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__solve_init_efc_332d2fcc *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _solve_init_efc_332d2fcc_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _solve_init_efc_332d2fcc_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _solve_init_efc_332d2fcc_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__solve_init_efc_332d2fcc *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && dim->size <= 0x7fffffff
        && ((_wp_args->solver_niter_out.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->ctx_search_dot_out.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->ctx_done_out.strides[0] == (int)sizeof(bool)));
    if (wp_linear_contiguous)
        _solve_init_efc_332d2fcc_cpu_forward_tasks<true>(dim, _wp_args);
    else
        _solve_init_efc_332d2fcc_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _solve_init_efc_332d2fcc_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__solve_init_efc_332d2fcc *_wp_args)
{
    _solve_init_efc_332d2fcc_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__scatter_solution_3c25285e {
    wp::array_t<wp::int32> dof_cdof_in;
    wp::array_t<wp::float32> x_in;
    wp::array_t<wp::float32> vec_out;
};


template <bool wp_linear_contiguous>
static void _scatter_solution_3c25285e_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__scatter_solution_3c25285e *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_dof_cdof_in = _wp_args->dof_cdof_in;
    wp::array_t<wp::float32> var_x_in = _wp_args->x_in;
    wp::array_t<wp::float32> var_vec_out = _wp_args->vec_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 2;
    wp::int32 var_5;
    const wp::int32 var_6 = 0;
    bool var_7;
    const wp::int32 var_8 = 0;
    wp::float32* var_9;
    wp::float32 var_10;
    const wp::int32 var_11 = 3;
    wp::float32 var_12;
    const wp::float32 var_13 = 0.0;
    //---------
    // forward
    // def _scatter_solution(                                                                 <L 4864>
    // worldid, i = wp.tid()                                                                  <L 4872>
    builtin_tid2d(var_0, var_1);
    // ci = dof_cdof_in[worldid, i]                                                           <L 4873>
    var_2 = wp::address(var_dof_cdof_in, var_0, var_1);
    var_5 = wp::load(var_2, var_dof_cdof_in, var_4);
    var_3 = wp::copy(var_5);
    // if ci >= 0:                                                                            <L 4874>
    var_7 = (var_3 >= var_6);
    if (var_7) {
        // vec_out[worldid, i] = x_in[worldid, ci, 0]                                         <L 4875>
        var_9 = wp::address(var_x_in, var_0, var_3, var_8);
        var_12 = wp::load(var_9, var_x_in, var_11);
        var_10 = wp::copy(var_12);
        wp::array_store(var_vec_out, var_0, var_1, var_10);
    }
    else {
        // vec_out[worldid, i] = 0.0  # frozen inactive DOF                                   <L 4877>
        wp::array_store(var_vec_out, var_0, var_1, var_13);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _scatter_solution_3c25285e_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__scatter_solution_3c25285e *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _scatter_solution_3c25285e_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _scatter_solution_3c25285e_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _scatter_solution_3c25285e_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__scatter_solution_3c25285e *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _scatter_solution_3c25285e_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _scatter_solution_3c25285e_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__scatter_solution_3c25285e *_wp_args)
{
    _scatter_solution_3c25285e_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__init_compact_inertia_48546221 {
    wp::array_t<wp::int32> ncdof_in;
    wp::array_t<wp::float32> M_c_out;
};


template <bool wp_linear_contiguous>
static void _init_compact_inertia_48546221_cpu_kernel_forward(
    wp::launch_bounds_t<3> dim,
    size_t task_index,
    wp_args__init_compact_inertia_48546221 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_ncdof_in = _wp_args->ncdof_in;
    wp::array_t<wp::float32> var_M_c_out = _wp_args->M_c_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    const wp::float32 var_3 = 0.0;
    bool var_4;
    bool var_5;
    wp::int32* var_6;
    bool var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    const wp::float32 var_10 = 1.0;
    wp::float32 var_11;
    //---------
    // forward
    // def _init_compact_inertia(                                                             <L 4736>
    // worldid, i, j = wp.tid()                                                               <L 4742>
    builtin_tid3d(var_0, var_1, var_2);
    // val = 0.0                                                                              <L 4743>
    // if i == j and i >= ncdof_in[worldid]:                                                  <L 4744>
    var_5 = (var_1 == var_2);
    var_4 = var_5;
    if (var_4) {
        var_6 = wp::address(var_ncdof_in, var_0);
        var_9 = wp::load(var_6, var_ncdof_in, var_8);
        var_7 = (var_1 >= var_9);
        var_4 = var_4 && var_7;
    }
    if (var_4) {
        // val = 1.0                                                                          <L 4745>
    }
    var_11 = wp::where(var_4, var_10, var_3);
    // M_c_out[worldid, i, j] = val                                                           <L 4746>
    wp::array_store(var_M_c_out, var_0, var_1, var_2, var_11);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _init_compact_inertia_48546221_cpu_forward_tasks(
    wp::launch_bounds_t<3> *dim,
    wp_args__init_compact_inertia_48546221 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _init_compact_inertia_48546221_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _init_compact_inertia_48546221_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _init_compact_inertia_48546221_cpu_forward_dispatch(
    wp::launch_bounds_t<3> *dim,
    wp_args__init_compact_inertia_48546221 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _init_compact_inertia_48546221_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _init_compact_inertia_48546221_cpu_forward(
    wp::launch_bounds_t<3> *dim,
    wp_args__init_compact_inertia_48546221 *_wp_args)
{
    _init_compact_inertia_48546221_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__gather_rhs_compact_48b89a4c {
    wp::array_t<wp::int32> cdof_dof_in;
    wp::array_t<wp::float32> vec_in;
    wp::array_t<wp::float32> rhs_out;
};


template <bool wp_linear_contiguous>
static void _gather_rhs_compact_48b89a4c_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__gather_rhs_compact_48b89a4c *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_cdof_dof_in = _wp_args->cdof_dof_in;
    wp::array_t<wp::float32> var_vec_in = _wp_args->vec_in;
    wp::array_t<wp::float32> var_rhs_out = _wp_args->rhs_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 2;
    wp::int32 var_5;
    const wp::int32 var_6 = 0;
    bool var_7;
    wp::float32* var_8;
    wp::float32 var_9;
    const wp::int32 var_10 = 2;
    wp::float32 var_11;
    const wp::int32 var_12 = 0;
    const wp::float32 var_13 = 0.0;
    const wp::int32 var_14 = 0;
    //---------
    // forward
    // def _gather_rhs_compact(                                                               <L 4847>
    // worldid, ci = wp.tid()                                                                 <L 4855>
    builtin_tid2d(var_0, var_1);
    // dof = cdof_dof_in[worldid, ci]                                                         <L 4856>
    var_2 = wp::address(var_cdof_dof_in, var_0, var_1);
    var_5 = wp::load(var_2, var_cdof_dof_in, var_4);
    var_3 = wp::copy(var_5);
    // if dof >= 0:                                                                           <L 4857>
    var_7 = (var_3 >= var_6);
    if (var_7) {
        // rhs_out[worldid, ci, 0] = vec_in[worldid, dof]                                     <L 4858>
        var_8 = wp::address(var_vec_in, var_0, var_3);
        var_11 = wp::load(var_8, var_vec_in, var_10);
        var_9 = wp::copy(var_11);
        wp::array_store(var_rhs_out, var_0, var_1, var_12, var_9);
    }
    else {
        // rhs_out[worldid, ci, 0] = 0.0                                                      <L 4860>
        wp::array_store(var_rhs_out, var_0, var_1, var_14, var_13);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _gather_rhs_compact_48b89a4c_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_rhs_compact_48b89a4c *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _gather_rhs_compact_48b89a4c_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _gather_rhs_compact_48b89a4c_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _gather_rhs_compact_48b89a4c_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_rhs_compact_48b89a4c *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _gather_rhs_compact_48b89a4c_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _gather_rhs_compact_48b89a4c_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_rhs_compact_48b89a4c *_wp_args)
{
    _gather_rhs_compact_48b89a4c_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__qfrc_constraint_from_grad_4e7e88b1 {
    wp::array_t<wp::float32> qfrc_smooth_in;
    wp::array_t<wp::float32> efc_Ma_in;
    wp::array_t<wp::float32> ctx_grad_in;
    wp::array_t<wp::float32> ctx_grad_scale_in;
    wp::array_t<wp::float32> qfrc_constraint_out;
};


template <bool wp_linear_contiguous>
static void _qfrc_constraint_from_grad_4e7e88b1_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__qfrc_constraint_from_grad_4e7e88b1 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_qfrc_smooth_in = _wp_args->qfrc_smooth_in;
    wp::array_t<wp::float32> var_efc_Ma_in = _wp_args->efc_Ma_in;
    wp::array_t<wp::float32> var_ctx_grad_in = _wp_args->ctx_grad_in;
    wp::array_t<wp::float32> var_ctx_grad_scale_in = _wp_args->ctx_grad_scale_in;
    wp::array_t<wp::float32> var_qfrc_constraint_out = _wp_args->qfrc_constraint_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::float32* var_2;
    wp::float32* var_3;
    wp::float32 var_4;
    const wp::int32 var_5 = 1;
    wp::float32 var_6;
    const wp::int32 var_7 = 2;
    wp::float32 var_8;
    wp::float32* var_9;
    wp::float32* var_10;
    wp::float32 var_11;
    const wp::int32 var_12 = 2;
    wp::float32 var_13;
    const wp::int32 var_14 = 2;
    wp::float32 var_15;
    wp::float32 var_16;
    //---------
    // forward
    // def _qfrc_constraint_from_grad(                                                        <L 2091>
    // worldid, dofid = wp.tid()                                                              <L 2101>
    builtin_tid2d(var_0, var_1);
    // grad = ctx_grad_scale_in[worldid] * ctx_grad_in[worldid, dofid]                        <L 2103>
    var_2 = wp::address(var_ctx_grad_scale_in, var_0);
    var_3 = wp::address(var_ctx_grad_in, var_0, var_1);
    var_6 = wp::load(var_2, var_ctx_grad_scale_in, var_5);
    var_8 = wp::load(var_3, var_ctx_grad_in, var_7);
    var_4 = wp::mul(var_6, var_8);
    // qfrc_constraint_out[worldid, dofid] = efc_Ma_in[worldid, dofid] - qfrc_smooth_in[worldid, dofid] - grad       <L 2104>
    var_9 = wp::address(var_efc_Ma_in, var_0, var_1);
    var_10 = wp::address(var_qfrc_smooth_in, var_0, var_1);
    var_13 = wp::load(var_9, var_efc_Ma_in, var_12);
    var_15 = wp::load(var_10, var_qfrc_smooth_in, var_14);
    var_11 = wp::sub(var_13, var_15);
    var_16 = wp::sub(var_11, var_4);
    wp::array_store(var_qfrc_constraint_out, var_0, var_1, var_16);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _qfrc_constraint_from_grad_4e7e88b1_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__qfrc_constraint_from_grad_4e7e88b1 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _qfrc_constraint_from_grad_4e7e88b1_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _qfrc_constraint_from_grad_4e7e88b1_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _qfrc_constraint_from_grad_4e7e88b1_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__qfrc_constraint_from_grad_4e7e88b1 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _qfrc_constraint_from_grad_4e7e88b1_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _qfrc_constraint_from_grad_4e7e88b1_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__qfrc_constraint_from_grad_4e7e88b1 *_wp_args)
{
    _qfrc_constraint_from_grad_4e7e88b1_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__scatter_dof_vecs_54d8b54e {
    wp::array_t<wp::int32> dof_cdof_in;
    wp::array_t<wp::float32> qacc_c_in;
    wp::array_t<wp::float32> qfrc_constraint_c_in;
    wp::array_t<wp::float32> qacc_out;
    wp::array_t<wp::float32> qfrc_constraint_out;
};


template <bool wp_linear_contiguous>
static void _scatter_dof_vecs_54d8b54e_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__scatter_dof_vecs_54d8b54e *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_dof_cdof_in = _wp_args->dof_cdof_in;
    wp::array_t<wp::float32> var_qacc_c_in = _wp_args->qacc_c_in;
    wp::array_t<wp::float32> var_qfrc_constraint_c_in = _wp_args->qfrc_constraint_c_in;
    wp::array_t<wp::float32> var_qacc_out = _wp_args->qacc_out;
    wp::array_t<wp::float32> var_qfrc_constraint_out = _wp_args->qfrc_constraint_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 2;
    wp::int32 var_5;
    const wp::int32 var_6 = 0;
    bool var_7;
    wp::float32* var_8;
    wp::float32 var_9;
    const wp::int32 var_10 = 2;
    wp::float32 var_11;
    wp::float32* var_12;
    wp::float32 var_13;
    const wp::int32 var_14 = 2;
    wp::float32 var_15;
    const wp::float32 var_16 = 0.0;
    const wp::float32 var_17 = 0.0;
    //---------
    // forward
    // def _scatter_dof_vecs(                                                                 <L 4939>
    // worldid, i = wp.tid()                                                                  <L 4949>
    builtin_tid2d(var_0, var_1);
    // ci = dof_cdof_in[worldid, i]                                                           <L 4950>
    var_2 = wp::address(var_dof_cdof_in, var_0, var_1);
    var_5 = wp::load(var_2, var_dof_cdof_in, var_4);
    var_3 = wp::copy(var_5);
    // if ci >= 0:                                                                            <L 4951>
    var_7 = (var_3 >= var_6);
    if (var_7) {
        // qacc_out[worldid, i] = qacc_c_in[worldid, ci]                                      <L 4952>
        var_8 = wp::address(var_qacc_c_in, var_0, var_3);
        var_11 = wp::load(var_8, var_qacc_c_in, var_10);
        var_9 = wp::copy(var_11);
        wp::array_store(var_qacc_out, var_0, var_1, var_9);
        // qfrc_constraint_out[worldid, i] = qfrc_constraint_c_in[worldid, ci]                <L 4953>
        var_12 = wp::address(var_qfrc_constraint_c_in, var_0, var_3);
        var_15 = wp::load(var_12, var_qfrc_constraint_c_in, var_14);
        var_13 = wp::copy(var_15);
        wp::array_store(var_qfrc_constraint_out, var_0, var_1, var_13);
    }
    else {
        // qacc_out[worldid, i] = 0.0                                                         <L 4955>
        wp::array_store(var_qacc_out, var_0, var_1, var_16);
        // qfrc_constraint_out[worldid, i] = 0.0                                              <L 4956>
        wp::array_store(var_qfrc_constraint_out, var_0, var_1, var_17);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _scatter_dof_vecs_54d8b54e_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__scatter_dof_vecs_54d8b54e *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _scatter_dof_vecs_54d8b54e_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _scatter_dof_vecs_54d8b54e_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _scatter_dof_vecs_54d8b54e_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__scatter_dof_vecs_54d8b54e *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _scatter_dof_vecs_54d8b54e_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _scatter_dof_vecs_54d8b54e_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__scatter_dof_vecs_54d8b54e *_wp_args)
{
    _scatter_dof_vecs_54d8b54e_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__add_rod_twist_metric_dense_6870d269 {
    wp::array_t<wp::float32> opt_timestep;
    wp::int32 opt_disableflags;
    wp::array_t<wp::int32> jnt_dofadr;
    wp::array_t<wp::int32> flex_bendingadr;
    wp::array_t<wp::float32> flex_bending;
    wp::array_t<wp::float32> flex_damping;
    wp::array_t<bool> flex_rigid;
    wp::array_t<bool> flex_rod_has_twist;
    wp::array_t<wp::int32> flex_rod_edgeadr;
    wp::array_t<wp::int32> flex_rod_edgenum;
    wp::array_t<wp::int32> flex_rodedge_jnt;
    wp::array_t<bool> ctx_done_in;
    wp::array_t<wp::float32> h_out;
};


template <bool wp_linear_contiguous>
static void _add_rod_twist_metric_dense_6870d269_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__add_rod_twist_metric_dense_6870d269 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_opt_timestep = _wp_args->opt_timestep;
    wp::int32 var_opt_disableflags = _wp_args->opt_disableflags;
    wp::array_t<wp::int32> var_jnt_dofadr = _wp_args->jnt_dofadr;
    wp::array_t<wp::int32> var_flex_bendingadr = _wp_args->flex_bendingadr;
    wp::array_t<wp::float32> var_flex_bending = _wp_args->flex_bending;
    wp::array_t<wp::float32> var_flex_damping = _wp_args->flex_damping;
    wp::array_t<bool> var_flex_rigid = _wp_args->flex_rigid;
    wp::array_t<bool> var_flex_rod_has_twist = _wp_args->flex_rod_has_twist;
    wp::array_t<wp::int32> var_flex_rod_edgeadr = _wp_args->flex_rod_edgeadr;
    wp::array_t<wp::int32> var_flex_rod_edgenum = _wp_args->flex_rod_edgenum;
    wp::array_t<wp::int32> var_flex_rodedge_jnt = _wp_args->flex_rodedge_jnt;
    wp::array_t<bool> var_ctx_done_in = _wp_args->ctx_done_in;
    wp::array_t<wp::float32> var_h_out = _wp_args->h_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    bool* var_2;
    const wp::int32 var_3 = 1;
    bool var_4;
    const wp::int32 var_5 = 1;
    bool var_6;
    bool var_7;
    bool* var_8;
    const wp::int32 var_9 = 1;
    bool var_10;
    bool var_11;
    bool var_12;
    wp::shape_t* var_13;
    const wp::int32 var_14 = 0;
    wp::int32 var_15;
    wp::shape_t var_16;
    wp::int32 var_17;
    wp::float32* var_18;
    wp::float32 var_19;
    const wp::int32 var_20 = 1;
    wp::float32 var_21;
    const wp::int32 var_22 = 32;
    wp::int32 var_23;
    const wp::float32 var_24 = 0.0;
    wp::float32 var_25;
    wp::float32 var_26;
    const wp::int32 var_27 = 64;
    wp::int32 var_28;
    const wp::float32 var_29 = 0.0;
    wp::float32 var_30;
    wp::float32* var_31;
    wp::float32 var_32;
    const wp::int32 var_33 = 1;
    wp::float32 var_34;
    wp::float32 var_35;
    wp::int32* var_36;
    wp::int32 var_37;
    const wp::int32 var_38 = 1;
    wp::int32 var_39;
    wp::float32* var_40;
    wp::int32 var_41;
    const wp::int32 var_42 = 1;
    wp::float32 var_43;
    bool var_44;
    const wp::float32 var_45 = 0.0;
    bool var_46;
    const wp::int32 var_47 = 0;
    bool var_48;
    wp::int32* var_49;
    wp::int32 var_50;
    const wp::int32 var_51 = 1;
    wp::int32 var_52;
    wp::range_t var_53;
    wp::int32 var_54;
    const wp::int32 var_55 = 1;
    wp::int32 var_56;
    const wp::int32 var_57 = 10;
    wp::int32 var_58;
    wp::int32 var_59;
    const wp::int32 var_60 = 8;
    wp::int32 var_61;
    wp::float32* var_62;
    wp::float32 var_63;
    const wp::int32 var_64 = 1;
    wp::float32 var_65;
    const wp::float32 var_66 = 0.0;
    bool var_67;
    wp::int32 var_68;
    wp::int32* var_69;
    wp::int32 var_70;
    const wp::int32 var_71 = 1;
    wp::int32 var_72;
    wp::int32 var_73;
    const wp::int32 var_74 = 1;
    wp::int32 var_75;
    wp::int32* var_76;
    wp::int32 var_77;
    const wp::int32 var_78 = 1;
    wp::int32 var_79;
    const wp::int32 var_80 = 0;
    bool var_81;
    wp::int32* var_82;
    wp::int32 var_83;
    const wp::int32 var_84 = 1;
    wp::int32 var_85;
    const wp::int32 var_86 = -1;
    wp::int32 var_87;
    const wp::int32 var_88 = 0;
    bool var_89;
    wp::int32* var_90;
    wp::int32 var_91;
    const wp::int32 var_92 = 1;
    wp::int32 var_93;
    const wp::int32 var_94 = -1;
    wp::int32 var_95;
    bool var_96;
    const wp::int32 var_97 = 0;
    bool var_98;
    const wp::int32 var_99 = 0;
    bool var_100;
    bool var_101;
    wp::int32 var_102;
    wp::int32 var_103;
    const wp::float32 var_104 = 2.0;
    wp::float32 var_105;
    wp::float32 var_106;
    wp::float32 var_107;
    //---------
    // forward
    // def _add_rod_twist_metric_dense(                                                       <L 2680>
    // worldid, flexid = wp.tid()                                                             <L 2698>
    builtin_tid2d(var_0, var_1);
    // if ctx_done_in[worldid]:                                                               <L 2699>
    var_2 = wp::address(var_ctx_done_in, var_0);
    var_4 = wp::load(var_2, var_ctx_done_in, var_3);
    if (var_4) {
        // return                                                                             <L 2700>
        return;
    }
    var_6 = wp::load(var_2, var_ctx_done_in, var_5);
    // if flex_rigid[flexid] or not support.rod_has_twist(flex_rod_has_twist, flexid):        <L 2701>
    var_8 = wp::address(var_flex_rigid, var_1);
    var_10 = wp::load(var_8, var_flex_rigid, var_9);
    var_7 = var_10;
    if (!var_7) {
        var_11 = rod_has_twist_0(var_flex_rod_has_twist, var_1);
        var_12 = wp::unot(var_11);
        var_7 = var_7 || var_12;
    }
    if (var_7) {
        // return                                                                             <L 2702>
        return;
    }
    // h_dt = opt_timestep[worldid % opt_timestep.shape[0]]                                   <L 2703>
    var_13 = &(var_opt_timestep.shape);
    var_16 = wp::load(var_13);
    var_15 = wp::extract(var_16, var_14);
    var_17 = wp::mod(var_0, var_15);
    var_18 = wp::address(var_opt_timestep, var_17);
    var_21 = wp::load(var_18, var_opt_timestep, var_20);
    var_19 = wp::copy(var_21);
    // s1 = 0.0 if (opt_disableflags & types.DisableBit.SPRING) else h_dt * h_dt              <L 2704>
    var_23 = wp::bit_and(var_opt_disableflags, var_22);
    if (var_23) {
    }
    else {
        var_25 = wp::mul(var_19, var_19);
    }
    var_26 = wp::where(var_23, var_24, var_25);
    // s2 = 0.0 if (opt_disableflags & types.DisableBit.DAMPER) else h_dt                     <L 2705>
    var_28 = wp::bit_and(var_opt_disableflags, var_27);
    if (var_28) {
    }
    else {
    }
    var_30 = wp::where(var_28, var_29, var_19);
    // scale_f = s1 + s2 * flex_damping[flexid]                                               <L 2706>
    var_31 = wp::address(var_flex_damping, var_1);
    var_34 = wp::load(var_31, var_flex_damping, var_33);
    var_32 = wp::mul(var_30, var_34);
    var_35 = wp::add(var_26, var_32);
    // b_adr = flex_bendingadr[flexid]                                                        <L 2707>
    var_36 = wp::address(var_flex_bendingadr, var_1);
    var_39 = wp::load(var_36, var_flex_bendingadr, var_38);
    var_37 = wp::copy(var_39);
    // nhinge = int(flex_bending[b_adr])                                                      <L 2708>
    var_40 = wp::address(var_flex_bending, var_37);
    var_43 = wp::load(var_40, var_flex_bending, var_42);
    var_41 = wp::int(var_43);
    // if scale_f <= 0.0 or nhinge <= 0:                                                      <L 2709>
    var_46 = (var_35 <= var_45);
    var_44 = var_46;
    if (!var_44) {
        var_48 = (var_41 <= var_47);
        var_44 = var_44 || var_48;
    }
    if (var_44) {
        // return                                                                             <L 2710>
        return;
    }
    // eadr = flex_rod_edgeadr[flexid]                                                        <L 2711>
    var_49 = wp::address(var_flex_rod_edgeadr, var_1);
    var_52 = wp::load(var_49, var_flex_rod_edgeadr, var_51);
    var_50 = wp::copy(var_52);
    // for hi in range(nhinge):                                                               <L 2712>
    var_53 = wp::range(var_41);
    start_for_3:;
        if (iter_cmp(var_53) == 0) goto end_for_3;
        var_54 = wp::iter_next(var_53);
        // kt = flex_bending[b_adr + 1 + types.ROD_HINGE_SIZE * hi + 8]                       <L 2713>
        var_56 = wp::add(var_37, var_55);
        var_58 = wp::mul(var_57, var_54);
        var_59 = wp::add(var_56, var_58);
        var_61 = wp::add(var_59, var_60);
        var_62 = wp::address(var_flex_bending, var_61);
        var_65 = wp::load(var_62, var_flex_bending, var_64);
        var_63 = wp::copy(var_65);
        // if kt <= 0.0:                                                                      <L 2714>
        var_67 = (var_63 <= var_66);
        if (var_67) {
            // continue                                                                       <L 2715>
            goto start_for_3;
        }
        // jnt0 = flex_rodedge_jnt[eadr + hi]                                                 <L 2716>
        var_68 = wp::add(var_50, var_54);
        var_69 = wp::address(var_flex_rodedge_jnt, var_68);
        var_72 = wp::load(var_69, var_flex_rodedge_jnt, var_71);
        var_70 = wp::copy(var_72);
        // jnt1 = flex_rodedge_jnt[eadr + hi + 1]                                             <L 2717>
        var_73 = wp::add(var_50, var_54);
        var_75 = wp::add(var_73, var_74);
        var_76 = wp::address(var_flex_rodedge_jnt, var_75);
        var_79 = wp::load(var_76, var_flex_rodedge_jnt, var_78);
        var_77 = wp::copy(var_79);
        // dof0 = jnt_dofadr[jnt0] if jnt0 >= 0 else -1                                       <L 2718>
        var_81 = (var_70 >= var_80);
        if (var_81) {
            var_82 = wp::address(var_jnt_dofadr, var_70);
            var_85 = wp::load(var_82, var_jnt_dofadr, var_84);
            var_83 = wp::copy(var_85);
        }
        else {
        }
        var_87 = wp::where(var_81, var_83, var_86);
        // dof1 = jnt_dofadr[jnt1] if jnt1 >= 0 else -1                                       <L 2719>
        var_89 = (var_77 >= var_88);
        if (var_89) {
            var_90 = wp::address(var_jnt_dofadr, var_77);
            var_93 = wp::load(var_90, var_jnt_dofadr, var_92);
            var_91 = wp::copy(var_93);
        }
        else {
        }
        var_95 = wp::where(var_89, var_91, var_94);
        // if dof0 < 0 or dof1 < 0 or dof0 == dof1:                                           <L 2720>
        var_98 = (var_87 < var_97);
        var_96 = var_98;
        if (!var_96) {
            var_100 = (var_95 < var_99);
            var_96 = var_96 || var_100;
        }
        if (!var_96) {
            var_101 = (var_87 == var_95);
            var_96 = var_96 || var_101;
        }
        if (var_96) {
            // continue                                                                       <L 2721>
            goto start_for_3;
        }
        // r = wp.min(dof0, dof1)                                                             <L 2722>
        var_102 = wp::min(var_87, var_95);
        // c = wp.max(dof0, dof1)                                                             <L 2723>
        var_103 = wp::max(var_87, var_95);
        // h_out[worldid, r, c] -= scale_f * 2.0 * kt                                         <L 2724>
        var_105 = wp::mul(var_35, var_104);
        var_106 = wp::mul(var_105, var_63);
        var_107 = wp::atomic_sub(var_h_out, var_0, var_102, var_103, var_106);
        goto start_for_3;
    end_for_3:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _add_rod_twist_metric_dense_6870d269_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__add_rod_twist_metric_dense_6870d269 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _add_rod_twist_metric_dense_6870d269_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _add_rod_twist_metric_dense_6870d269_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _add_rod_twist_metric_dense_6870d269_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__add_rod_twist_metric_dense_6870d269 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _add_rod_twist_metric_dense_6870d269_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _add_rod_twist_metric_dense_6870d269_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__add_rod_twist_metric_dense_6870d269 *_wp_args)
{
    _add_rod_twist_metric_dense_6870d269_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__zero_qfrc_constraint_sparse_6b3cbe94 {
    wp::array_t<wp::int32> state_changed_count_in;
    wp::array_t<bool> ctx_done_in;
    wp::array_t<wp::float32> qfrc_constraint_out;
};


template <bool wp_linear_contiguous>
static void _zero_qfrc_constraint_sparse_6b3cbe94_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__zero_qfrc_constraint_sparse_6b3cbe94 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_state_changed_count_in = _wp_args->state_changed_count_in;
    wp::array_t<bool> var_ctx_done_in = _wp_args->ctx_done_in;
    wp::array_t<wp::float32> var_qfrc_constraint_out = _wp_args->qfrc_constraint_out;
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
    const wp::int32 var_8 = 0;
    bool var_9;
    const wp::int32 var_10 = 1;
    wp::int32 var_11;
    const wp::float32 var_12 = 0.0;
    //---------
    // forward
    // def _zero_qfrc_constraint_sparse(                                                      <L 2017>
    // worldid, dofid = wp.tid()                                                              <L 2025>
    builtin_tid2d(var_0, var_1);
    // if ctx_done_in[worldid]:                                                               <L 2027>
    var_2 = wp::address(var_ctx_done_in, var_0);
    var_4 = wp::load(var_2, var_ctx_done_in, var_3);
    if (var_4) {
        // return                                                                             <L 2028>
        return;
    }
    var_6 = wp::load(var_2, var_ctx_done_in, var_5);
    // if state_changed_count_in[worldid] == 0:                                               <L 2030>
    var_7 = wp::address(var_state_changed_count_in, var_0);
    var_11 = wp::load(var_7, var_state_changed_count_in, var_10);
    var_9 = (var_11 == var_8);
    if (var_9) {
        // return                                                                             <L 2031>
        return;
    }
    // qfrc_constraint_out[worldid, dofid] = 0.0                                              <L 2033>
    wp::array_store(var_qfrc_constraint_out, var_0, var_1, var_12);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _zero_qfrc_constraint_sparse_6b3cbe94_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__zero_qfrc_constraint_sparse_6b3cbe94 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _zero_qfrc_constraint_sparse_6b3cbe94_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _zero_qfrc_constraint_sparse_6b3cbe94_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _zero_qfrc_constraint_sparse_6b3cbe94_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__zero_qfrc_constraint_sparse_6b3cbe94 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _zero_qfrc_constraint_sparse_6b3cbe94_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _zero_qfrc_constraint_sparse_6b3cbe94_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__zero_qfrc_constraint_sparse_6b3cbe94 *_wp_args)
{
    _zero_qfrc_constraint_sparse_6b3cbe94_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__gather_J_dense_7f22c6f3 {
    wp::array_t<wp::int32> nefc_in;
    wp::array_t<wp::int32> dof_cdof_in;
    wp::array_t<wp::float32> J_in;
    wp::array_t<wp::float32> J_c_out;
};


template <bool wp_linear_contiguous>
static void _gather_J_dense_7f22c6f3_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__gather_J_dense_7f22c6f3 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_nefc_in = _wp_args->nefc_in;
    wp::array_t<wp::int32> var_dof_cdof_in = _wp_args->dof_cdof_in;
    wp::array_t<wp::float32> var_J_in = _wp_args->J_in;
    wp::array_t<wp::float32> var_J_c_out = _wp_args->J_c_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    bool var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    wp::shape_t* var_6;
    const wp::int32 var_7 = 1;
    wp::int32 var_8;
    wp::shape_t var_9;
    wp::range_t var_10;
    wp::int32 var_11;
    wp::int32* var_12;
    wp::int32 var_13;
    const wp::int32 var_14 = 2;
    wp::int32 var_15;
    const wp::int32 var_16 = 0;
    bool var_17;
    wp::float32* var_18;
    wp::float32 var_19;
    const wp::int32 var_20 = 3;
    wp::float32 var_21;
    //---------
    // forward
    // def _gather_J_dense(                                                                   <L 4984>
    // worldid, efcid = wp.tid()                                                              <L 4993>
    builtin_tid2d(var_0, var_1);
    // if efcid >= nefc_in[worldid]:                                                          <L 4994>
    var_2 = wp::address(var_nefc_in, var_0);
    var_5 = wp::load(var_2, var_nefc_in, var_4);
    var_3 = (var_1 >= var_5);
    if (var_3) {
        // return                                                                             <L 4995>
        return;
    }
    // nv = dof_cdof_in.shape[1]                                                              <L 4996>
    var_6 = &(var_dof_cdof_in.shape);
    var_9 = wp::load(var_6);
    var_8 = wp::extract(var_9, var_7);
    // for j in range(nv):                                                                    <L 4997>
    var_10 = wp::range(var_8);
    start_for_1:;
        if (iter_cmp(var_10) == 0) goto end_for_1;
        var_11 = wp::iter_next(var_10);
        // cj = dof_cdof_in[worldid, j]                                                       <L 4998>
        var_12 = wp::address(var_dof_cdof_in, var_0, var_11);
        var_15 = wp::load(var_12, var_dof_cdof_in, var_14);
        var_13 = wp::copy(var_15);
        // if cj >= 0:                                                                        <L 4999>
        var_17 = (var_13 >= var_16);
        if (var_17) {
            // J_c_out[worldid, efcid, cj] = J_in[worldid, efcid, j]                          <L 5000>
            var_18 = wp::address(var_J_in, var_0, var_1, var_11);
            var_21 = wp::load(var_18, var_J_in, var_20);
            var_19 = wp::copy(var_21);
            wp::array_store(var_J_c_out, var_0, var_1, var_13, var_19);
        }
        goto start_for_1;
    end_for_1:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _gather_J_dense_7f22c6f3_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_J_dense_7f22c6f3 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _gather_J_dense_7f22c6f3_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _gather_J_dense_7f22c6f3_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _gather_J_dense_7f22c6f3_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_J_dense_7f22c6f3 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _gather_J_dense_7f22c6f3_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _gather_J_dense_7f22c6f3_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_J_dense_7f22c6f3 *_wp_args)
{
    _gather_J_dense_7f22c6f3_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__gather_M_sparse_8250c474 {
    wp::array_t<wp::int32> M_rownnz;
    wp::array_t<wp::int32> M_rowadr;
    wp::array_t<wp::int32> M_colind;
    wp::array_t<wp::float32> M_in;
    wp::array_t<wp::int32> dof_cdof_in;
    wp::array_t<wp::float32> M_c_out;
};


template <bool wp_linear_contiguous>
static void _gather_M_sparse_8250c474_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__gather_M_sparse_8250c474 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_M_rownnz = _wp_args->M_rownnz;
    wp::array_t<wp::int32> var_M_rowadr = _wp_args->M_rowadr;
    wp::array_t<wp::int32> var_M_colind = _wp_args->M_colind;
    wp::array_t<wp::float32> var_M_in = _wp_args->M_in;
    wp::array_t<wp::int32> var_dof_cdof_in = _wp_args->dof_cdof_in;
    wp::array_t<wp::float32> var_M_c_out = _wp_args->M_c_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 2;
    wp::int32 var_5;
    const wp::int32 var_6 = 0;
    bool var_7;
    wp::int32* var_8;
    wp::int32 var_9;
    const wp::int32 var_10 = 1;
    wp::int32 var_11;
    wp::int32* var_12;
    wp::range_t var_13;
    const wp::int32 var_14 = 1;
    wp::int32 var_15;
    wp::int32 var_16;
    wp::int32 var_17;
    wp::int32* var_18;
    const wp::int32 var_19 = 1;
    wp::int32 var_20;
    wp::int32* var_21;
    wp::int32 var_22;
    const wp::int32 var_23 = 2;
    wp::int32 var_24;
    const wp::int32 var_25 = 0;
    bool var_26;
    wp::float32* var_27;
    wp::float32 var_28;
    const wp::int32 var_29 = 2;
    wp::float32 var_30;
    //---------
    // forward
    // def _gather_M_sparse(                                                                  <L 4821>
    // worldid, i = wp.tid()                                                                  <L 4832>
    builtin_tid2d(var_0, var_1);
    // ci = dof_cdof_in[worldid, i]                                                           <L 4833>
    var_2 = wp::address(var_dof_cdof_in, var_0, var_1);
    var_5 = wp::load(var_2, var_dof_cdof_in, var_4);
    var_3 = wp::copy(var_5);
    // if ci < 0:                                                                             <L 4834>
    var_7 = (var_3 < var_6);
    if (var_7) {
        // return                                                                             <L 4835>
        return;
    }
    // rowadr = M_rowadr[i]                                                                   <L 4836>
    var_8 = wp::address(var_M_rowadr, var_1);
    var_11 = wp::load(var_8, var_M_rowadr, var_10);
    var_9 = wp::copy(var_11);
    // for k in range(M_rownnz[i]):                                                           <L 4837>
    var_12 = wp::address(var_M_rownnz, var_1);
    var_15 = wp::load(var_12, var_M_rownnz, var_14);
    var_13 = wp::range(var_15);
    start_for_1:;
        if (iter_cmp(var_13) == 0) goto end_for_1;
        var_16 = wp::iter_next(var_13);
        // adr = rowadr + k                                                                   <L 4838>
        var_17 = wp::add(var_9, var_16);
        // cj = dof_cdof_in[worldid, M_colind[adr]]                                           <L 4839>
        var_18 = wp::address(var_M_colind, var_17);
        var_20 = wp::load(var_18, var_M_colind, var_19);
        var_21 = wp::address(var_dof_cdof_in, var_0, var_20);
        var_24 = wp::load(var_21, var_dof_cdof_in, var_23);
        var_22 = wp::copy(var_24);
        // if cj >= 0:                                                                        <L 4840>
        var_26 = (var_22 >= var_25);
        if (var_26) {
            // val = M_in[worldid, adr]                                                       <L 4841>
            var_27 = wp::address(var_M_in, var_0, var_17);
            var_30 = wp::load(var_27, var_M_in, var_29);
            var_28 = wp::copy(var_30);
            // M_c_out[worldid, ci, cj] = val                                                 <L 4842>
            wp::array_store(var_M_c_out, var_0, var_3, var_22, var_28);
            // M_c_out[worldid, cj, ci] = val                                                 <L 4843>
            wp::array_store(var_M_c_out, var_0, var_22, var_3, var_28);
        }
        goto start_for_1;
    end_for_1:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _gather_M_sparse_8250c474_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_M_sparse_8250c474 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _gather_M_sparse_8250c474_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _gather_M_sparse_8250c474_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _gather_M_sparse_8250c474_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_M_sparse_8250c474 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _gather_M_sparse_8250c474_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _gather_M_sparse_8250c474_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_M_sparse_8250c474 *_wp_args)
{
    _gather_M_sparse_8250c474_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__update_gradient_h_incremental_9c0c45bc {
    wp::array_t<wp::float32> efc_J_in;
    wp::array_t<wp::float32> efc_D_in;
    wp::array_t<wp::int32> efc_state_in;
    wp::array_t<wp::int32> quad_changed_ids_in;
    wp::array_t<wp::int32> quad_changed_count_in;
    wp::array_t<wp::float32> ctx_h_out;
};


template <bool wp_linear_contiguous>
static void _update_gradient_h_incremental_9c0c45bc_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__update_gradient_h_incremental_9c0c45bc *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_efc_J_in = _wp_args->efc_J_in;
    wp::array_t<wp::float32> var_efc_D_in = _wp_args->efc_D_in;
    wp::array_t<wp::int32> var_efc_state_in = _wp_args->efc_state_in;
    wp::array_t<wp::int32> var_quad_changed_ids_in = _wp_args->quad_changed_ids_in;
    wp::array_t<wp::int32> var_quad_changed_count_in = _wp_args->quad_changed_count_in;
    wp::array_t<wp::float32> var_ctx_h_out = _wp_args->ctx_h_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    const wp::int32 var_6 = 0;
    bool var_7;
    const wp::int32 var_8 = 1;
    const wp::int32 var_9 = 8;
    wp::int32 var_10;
    wp::int32 var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::int32 var_14;
    const wp::int32 var_15 = 1;
    wp::int32 var_16;
    const wp::int32 var_17 = 2;
    wp::int32 var_18;
    const wp::int32 var_19 = 1;
    wp::int32 var_20;
    wp::int32 var_21;
    const wp::int32 var_22 = 2;
    wp::int32 var_23;
    wp::int32 var_24;
    const wp::float32 var_25 = 0.0;
    wp::float32 var_26;
    wp::range_t var_27;
    wp::int32 var_28;
    wp::int32* var_29;
    wp::int32 var_30;
    const wp::int32 var_31 = 2;
    wp::int32 var_32;
    wp::float32* var_33;
    wp::float32 var_34;
    const wp::int32 var_35 = 3;
    wp::float32 var_36;
    const wp::float32 var_37 = 0.0;
    bool var_38;
    wp::float32* var_39;
    wp::float32 var_40;
    const wp::int32 var_41 = 3;
    wp::float32 var_42;
    const wp::float32 var_43 = 0.0;
    bool var_44;
    wp::float32* var_45;
    wp::float32 var_46;
    const wp::int32 var_47 = 2;
    wp::float32 var_48;
    wp::int32* var_49;
    const wp::int32 var_50 = 1;
    bool var_51;
    const wp::int32 var_52 = 2;
    wp::int32 var_53;
    wp::float32 var_54;
    wp::float32 var_55;
    wp::float32 var_56;
    wp::float32 var_57;
    wp::float32 var_58;
    wp::float32 var_59;
    wp::float32 var_60;
    const wp::float32 var_61 = 0.0;
    bool var_62;
    wp::float32 var_63;
    //---------
    // forward
    // def _update_gradient_h_incremental(                                                    <L 2146>
    // worldid, elementid = wp.tid()                                                          <L 2162>
    builtin_tid2d(var_0, var_1);
    // n_changes = quad_changed_count_in[worldid]                                             <L 2164>
    var_2 = wp::address(var_quad_changed_count_in, var_0);
    var_5 = wp::load(var_2, var_quad_changed_count_in, var_4);
    var_3 = wp::copy(var_5);
    // if n_changes == 0:                                                                     <L 2165>
    var_7 = (var_3 == var_6);
    if (var_7) {
        // return                                                                             <L 2166>
        return;
    }
    // col = (int(wp.sqrt(float(1 + 8 * elementid))) - 1) // 2                                <L 2169>
    var_10 = wp::mul(var_9, var_1);
    var_11 = wp::add(var_8, var_10);
    var_12 = wp::float(var_11);
    var_13 = wp::sqrt(var_12);
    var_14 = wp::int(var_13);
    var_16 = wp::sub(var_14, var_15);
    var_18 = wp::floordiv(var_16, var_17);
    // row = elementid - (col * (col + 1)) // 2                                               <L 2170>
    var_20 = wp::add(var_18, var_19);
    var_21 = wp::mul(var_18, var_20);
    var_23 = wp::floordiv(var_21, var_22);
    var_24 = wp::sub(var_1, var_23);
    // delta = float(0.0)                                                                     <L 2172>
    var_26 = wp::float(var_25);
    // for change_idx in range(n_changes):                                                    <L 2173>
    var_27 = wp::range(var_3);
    start_for_1:;
        if (iter_cmp(var_27) == 0) goto end_for_1;
        var_28 = wp::iter_next(var_27);
        // efcid = quad_changed_ids_in[worldid, change_idx]                                   <L 2174>
        var_29 = wp::address(var_quad_changed_ids_in, var_0, var_28);
        var_32 = wp::load(var_29, var_quad_changed_ids_in, var_31);
        var_30 = wp::copy(var_32);
        // Jrow = efc_J_in[worldid, efcid, row]                                               <L 2175>
        var_33 = wp::address(var_efc_J_in, var_0, var_30, var_24);
        var_36 = wp::load(var_33, var_efc_J_in, var_35);
        var_34 = wp::copy(var_36);
        // if Jrow == 0.0:                                                                    <L 2176>
        var_38 = (var_34 == var_37);
        if (var_38) {
            // continue                                                                       <L 2177>
            goto start_for_1;
        }
        // Jcol = efc_J_in[worldid, efcid, col]                                               <L 2178>
        var_39 = wp::address(var_efc_J_in, var_0, var_30, var_18);
        var_42 = wp::load(var_39, var_efc_J_in, var_41);
        var_40 = wp::copy(var_42);
        // if Jcol == 0.0:                                                                    <L 2179>
        var_44 = (var_40 == var_43);
        if (var_44) {
            // continue                                                                       <L 2180>
            goto start_for_1;
        }
        // D = efc_D_in[worldid, efcid]                                                       <L 2182>
        var_45 = wp::address(var_efc_D_in, var_0, var_30);
        var_48 = wp::load(var_45, var_efc_D_in, var_47);
        var_46 = wp::copy(var_48);
        // if efc_state_in[worldid, efcid] == types.ConstraintState.QUADRATIC.value:          <L 2183>
        var_49 = wp::address(var_efc_state_in, var_0, var_30);
        var_53 = wp::load(var_49, var_efc_state_in, var_52);
        var_51 = (var_53 == var_50);
        if (var_51) {
            // delta += D * Jrow * Jcol                                                       <L 2184>
            var_54 = wp::mul(var_46, var_34);
            var_55 = wp::mul(var_54, var_40);
            var_56 = wp::add(var_26, var_55);
        }
        else {
            // delta -= D * Jrow * Jcol                                                       <L 2186>
            var_57 = wp::mul(var_46, var_34);
            var_58 = wp::mul(var_57, var_40);
            var_59 = wp::sub(var_26, var_58);
        }
        var_60 = wp::where(var_51, var_56, var_59);
        wp::assign(var_26, var_60);
        goto start_for_1;
    end_for_1:;
    // if delta != 0.0:                                                                       <L 2188>
    var_62 = (var_26 != var_61);
    if (var_62) {
        // ctx_h_out[worldid, row, col] += delta                                              <L 2189>
        var_63 = wp::atomic_add(var_ctx_h_out, var_0, var_24, var_18, var_26);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _update_gradient_h_incremental_9c0c45bc_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_gradient_h_incremental_9c0c45bc *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _update_gradient_h_incremental_9c0c45bc_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _update_gradient_h_incremental_9c0c45bc_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _update_gradient_h_incremental_9c0c45bc_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_gradient_h_incremental_9c0c45bc *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _update_gradient_h_incremental_9c0c45bc_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _update_gradient_h_incremental_9c0c45bc_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_gradient_h_incremental_9c0c45bc *_wp_args)
{
    _update_gradient_h_incremental_9c0c45bc_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__gather_dof_vecs_compact_a4bcec76 {
    wp::array_t<wp::float32> qacc_warmstart_in;
    wp::array_t<wp::float32> qfrc_smooth_in;
    wp::array_t<wp::float32> qacc_smooth_in;
    wp::array_t<wp::int32> cdof_dof_in;
    wp::array_t<wp::float32> qfrc_smooth_c_out;
    wp::array_t<wp::float32> qacc_smooth_c_out;
    wp::array_t<wp::float32> qacc_warmstart_c_out;
};


template <bool wp_linear_contiguous>
static void _gather_dof_vecs_compact_a4bcec76_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__gather_dof_vecs_compact_a4bcec76 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_qacc_warmstart_in = _wp_args->qacc_warmstart_in;
    wp::array_t<wp::float32> var_qfrc_smooth_in = _wp_args->qfrc_smooth_in;
    wp::array_t<wp::float32> var_qacc_smooth_in = _wp_args->qacc_smooth_in;
    wp::array_t<wp::int32> var_cdof_dof_in = _wp_args->cdof_dof_in;
    wp::array_t<wp::float32> var_qfrc_smooth_c_out = _wp_args->qfrc_smooth_c_out;
    wp::array_t<wp::float32> var_qacc_smooth_c_out = _wp_args->qacc_smooth_c_out;
    wp::array_t<wp::float32> var_qacc_warmstart_c_out = _wp_args->qacc_warmstart_c_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 2;
    wp::int32 var_5;
    const wp::int32 var_6 = 0;
    bool var_7;
    wp::float32* var_8;
    wp::float32 var_9;
    const wp::int32 var_10 = 2;
    wp::float32 var_11;
    wp::float32* var_12;
    wp::float32 var_13;
    const wp::int32 var_14 = 2;
    wp::float32 var_15;
    wp::float32* var_16;
    wp::float32 var_17;
    const wp::int32 var_18 = 2;
    wp::float32 var_19;
    const wp::float32 var_20 = 0.0;
    const wp::float32 var_21 = 0.0;
    const wp::float32 var_22 = 0.0;
    //---------
    // forward
    // def _gather_dof_vecs_compact(                                                          <L 4915>
    // worldid, ci = wp.tid()                                                                 <L 4926>
    builtin_tid2d(var_0, var_1);
    // dof = cdof_dof_in[worldid, ci]                                                         <L 4927>
    var_2 = wp::address(var_cdof_dof_in, var_0, var_1);
    var_5 = wp::load(var_2, var_cdof_dof_in, var_4);
    var_3 = wp::copy(var_5);
    // if dof >= 0:                                                                           <L 4928>
    var_7 = (var_3 >= var_6);
    if (var_7) {
        // qfrc_smooth_c_out[worldid, ci] = qfrc_smooth_in[worldid, dof]                      <L 4929>
        var_8 = wp::address(var_qfrc_smooth_in, var_0, var_3);
        var_11 = wp::load(var_8, var_qfrc_smooth_in, var_10);
        var_9 = wp::copy(var_11);
        wp::array_store(var_qfrc_smooth_c_out, var_0, var_1, var_9);
        // qacc_smooth_c_out[worldid, ci] = qacc_smooth_in[worldid, dof]                      <L 4930>
        var_12 = wp::address(var_qacc_smooth_in, var_0, var_3);
        var_15 = wp::load(var_12, var_qacc_smooth_in, var_14);
        var_13 = wp::copy(var_15);
        wp::array_store(var_qacc_smooth_c_out, var_0, var_1, var_13);
        // qacc_warmstart_c_out[worldid, ci] = qacc_warmstart_in[worldid, dof]                <L 4931>
        var_16 = wp::address(var_qacc_warmstart_in, var_0, var_3);
        var_19 = wp::load(var_16, var_qacc_warmstart_in, var_18);
        var_17 = wp::copy(var_19);
        wp::array_store(var_qacc_warmstart_c_out, var_0, var_1, var_17);
    }
    else {
        // qfrc_smooth_c_out[worldid, ci] = 0.0                                               <L 4933>
        wp::array_store(var_qfrc_smooth_c_out, var_0, var_1, var_20);
        // qacc_smooth_c_out[worldid, ci] = 0.0                                               <L 4934>
        wp::array_store(var_qacc_smooth_c_out, var_0, var_1, var_21);
        // qacc_warmstart_c_out[worldid, ci] = 0.0                                            <L 4935>
        wp::array_store(var_qacc_warmstart_c_out, var_0, var_1, var_22);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _gather_dof_vecs_compact_a4bcec76_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_dof_vecs_compact_a4bcec76 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _gather_dof_vecs_compact_a4bcec76_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _gather_dof_vecs_compact_a4bcec76_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _gather_dof_vecs_compact_a4bcec76_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_dof_vecs_compact_a4bcec76 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _gather_dof_vecs_compact_a4bcec76_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _gather_dof_vecs_compact_a4bcec76_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__gather_dof_vecs_compact_a4bcec76 *_wp_args)
{
    _gather_dof_vecs_compact_a4bcec76_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__noslip_state_ac96cbb2 {
    wp::array_t<wp::float32> opt_impratio_invsqrt;
    wp::array_t<wp::int32> nefc_in;
    wp::array_t<wp::vec_t<5, wp::float32>> contact_friction_in;
    wp::array_t<wp::int32> contact_dim_in;
    wp::array_t<wp::int32> contact_efc_address_in;
    wp::array_t<wp::int32> efc_type_in;
    wp::array_t<wp::int32> efc_id_in;
    wp::array_t<wp::float32> efc_frictionloss_in;
    wp::array_t<wp::float32> efc_force_in;
    wp::int32 njmax_in;
    wp::array_t<wp::int32> efc_state_out;
};


template <bool wp_linear_contiguous>
static void _noslip_state_ac96cbb2_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__noslip_state_ac96cbb2 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_opt_impratio_invsqrt = _wp_args->opt_impratio_invsqrt;
    wp::array_t<wp::int32> var_nefc_in = _wp_args->nefc_in;
    wp::array_t<wp::vec_t<5, wp::float32>> var_contact_friction_in = _wp_args->contact_friction_in;
    wp::array_t<wp::int32> var_contact_dim_in = _wp_args->contact_dim_in;
    wp::array_t<wp::int32> var_contact_efc_address_in = _wp_args->contact_efc_address_in;
    wp::array_t<wp::int32> var_efc_type_in = _wp_args->efc_type_in;
    wp::array_t<wp::int32> var_efc_id_in = _wp_args->efc_id_in;
    wp::array_t<wp::float32> var_efc_frictionloss_in = _wp_args->efc_frictionloss_in;
    wp::array_t<wp::float32> var_efc_force_in = _wp_args->efc_force_in;
    wp::int32 var_njmax_in = _wp_args->njmax_in;
    wp::array_t<wp::int32> var_efc_state_out = _wp_args->efc_state_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    bool var_6;
    wp::int32* var_7;
    wp::int32 var_8;
    const wp::int32 var_9 = 2;
    wp::int32 var_10;
    wp::float32* var_11;
    wp::float32 var_12;
    const wp::int32 var_13 = 2;
    wp::float32 var_14;
    const wp::int32 var_15 = 1;
    const wp::int32 var_16 = 1;
    wp::int32 var_17;
    const wp::int32 var_18 = 0;
    const wp::int32 var_19 = 0;
    wp::int32 var_20;
    bool var_21;
    const wp::int32 var_22 = 1;
    const wp::int32 var_23 = 1;
    wp::int32 var_24;
    bool var_25;
    const wp::int32 var_26 = 1;
    const wp::int32 var_27 = 1;
    wp::int32 var_28;
    bool var_29;
    const wp::int32 var_30 = 2;
    const wp::int32 var_31 = 2;
    wp::int32 var_32;
    bool var_33;
    wp::float32* var_34;
    wp::float32 var_35;
    const wp::int32 var_36 = 2;
    wp::float32 var_37;
    wp::float32 var_38;
    bool var_39;
    const wp::int32 var_40 = 3;
    const wp::int32 var_41 = 3;
    wp::int32 var_42;
    bool var_43;
    const wp::int32 var_44 = 2;
    const wp::int32 var_45 = 2;
    wp::int32 var_46;
    wp::int32 var_47;
    wp::int32 var_48;
    const wp::int32 var_49 = 7;
    const wp::int32 var_50 = 7;
    wp::int32 var_51;
    bool var_52;
    wp::int32* var_53;
    wp::int32 var_54;
    const wp::int32 var_55 = 2;
    wp::int32 var_56;
    const wp::int32 var_57 = 0;
    wp::int32* var_58;
    wp::int32 var_59;
    const wp::int32 var_60 = 2;
    wp::int32 var_61;
    wp::int32* var_62;
    wp::int32 var_63;
    const wp::int32 var_64 = 1;
    wp::int32 var_65;
    wp::vec_t<5, wp::float32>* var_66;
    wp::vec_t<5, wp::float32> var_67;
    const wp::int32 var_68 = 1;
    wp::vec_t<5, wp::float32> var_69;
    const wp::int32 var_70 = 0;
    wp::float32 var_71;
    wp::shape_t* var_72;
    const wp::int32 var_73 = 0;
    wp::int32 var_74;
    wp::shape_t var_75;
    wp::int32 var_76;
    wp::float32* var_77;
    wp::float32 var_78;
    const wp::int32 var_79 = 1;
    wp::float32 var_80;
    wp::float32* var_81;
    wp::float32 var_82;
    const wp::int32 var_83 = 2;
    wp::float32 var_84;
    const wp::float32 var_85 = 0.0;
    wp::float32 var_86;
    const wp::int32 var_87 = 1;
    wp::range_t var_88;
    wp::int32 var_89;
    wp::int32 var_90;
    bool var_91;
    wp::int32 var_92;
    wp::float32* var_93;
    const wp::int32 var_94 = 1;
    wp::int32 var_95;
    wp::float32 var_96;
    wp::float32 var_97;
    const wp::int32 var_98 = 2;
    wp::float32 var_99;
    wp::float32 var_100;
    wp::float32 var_101;
    wp::float32 var_102;
    wp::float32 var_103;
    const wp::int32 var_104 = 4;
    const wp::int32 var_105 = 4;
    wp::int32 var_106;
    wp::float32 var_107;
    bool var_108;
    const wp::int32 var_109 = 0;
    const wp::int32 var_110 = 0;
    wp::int32 var_111;
    wp::float32 var_112;
    wp::float32 var_113;
    const wp::float32 var_114 = 0.0;
    bool var_115;
    const wp::int32 var_116 = 1;
    const wp::int32 var_117 = 1;
    wp::int32 var_118;
    wp::int32 var_119;
    wp::int32 var_120;
    const wp::float32 var_121 = 0.0;
    bool var_122;
    const wp::int32 var_123 = 0;
    const wp::int32 var_124 = 0;
    wp::int32 var_125;
    wp::int32 var_126;
    wp::int32 var_127;
    wp::int32 var_128;
    wp::int32 var_129;
    //---------
    // forward
    // def _noslip_state(                                                                     <L 6022>
    // worldid, efcid = wp.tid()                                                              <L 6039>
    builtin_tid2d(var_0, var_1);
    // nefc = wp.min(nefc_in[worldid], njmax_in)                                              <L 6040>
    var_2 = wp::address(var_nefc_in, var_0);
    var_5 = wp::load(var_2, var_nefc_in, var_4);
    var_3 = wp::min(var_5, var_njmax_in);
    // if efcid >= nefc:                                                                      <L 6042>
    var_6 = (var_1 >= var_3);
    if (var_6) {
        // return                                                                             <L 6043>
        return;
    }
    // efc_type = efc_type_in[worldid, efcid]                                                 <L 6045>
    var_7 = wp::address(var_efc_type_in, var_0, var_1);
    var_10 = wp::load(var_7, var_efc_type_in, var_9);
    var_8 = wp::copy(var_10);
    // force = efc_force_in[worldid, efcid]                                                   <L 6046>
    var_11 = wp::address(var_efc_force_in, var_0, var_1);
    var_14 = wp::load(var_11, var_efc_force_in, var_13);
    var_12 = wp::copy(var_14);
    // state = int(types.ConstraintState.QUADRATIC)                                           <L 6048>
    var_17 = wp::int(var_16);
    // if efc_type == int(types.ConstraintType.EQUALITY):                                     <L 6049>
    var_20 = wp::int(var_19);
    var_21 = (var_8 == var_20);
    if (var_21) {
        // state = int(types.ConstraintState.QUADRATIC)                                       <L 6050>
        var_24 = wp::int(var_23);
    }
    else {
        // elif efc_type == int(types.ConstraintType.FRICTION_DOF) or efc_type == int(types.ConstraintType.FRICTION_TENDON):       <L 6051>
        var_28 = wp::int(var_27);
        var_29 = (var_8 == var_28);
        var_25 = var_29;
        if (!var_25) {
            var_32 = wp::int(var_31);
            var_33 = (var_8 == var_32);
            var_25 = var_25 || var_33;
        }
        if (var_25) {
            // frictionloss = efc_frictionloss_in[worldid, efcid]                             <L 6052>
            var_34 = wp::address(var_efc_frictionloss_in, var_0, var_1);
            var_37 = wp::load(var_34, var_efc_frictionloss_in, var_36);
            var_35 = wp::copy(var_37);
            // if force <= -frictionloss:                                                     <L 6053>
            var_38 = wp::neg(var_35);
            var_39 = (var_12 <= var_38);
            if (var_39) {
                // state = int(types.ConstraintState.LINEARPOS)                               <L 6054>
                var_42 = wp::int(var_41);
            }
            else {
                // elif force >= frictionloss:                                                <L 6055>
                var_43 = (var_12 >= var_35);
                if (var_43) {
                    // state = int(types.ConstraintState.LINEARNEG)                           <L 6056>
                    var_46 = wp::int(var_45);
                }
                var_47 = wp::where(var_43, var_46, var_17);
            }
            var_48 = wp::where(var_39, var_42, var_47);
        }
        else {
            // elif efc_type == int(types.ConstraintType.CONTACT_ELLIPTIC):                   <L 6057>
            var_51 = wp::int(var_50);
            var_52 = (var_8 == var_51);
            if (var_52) {
                // conid = efc_id_in[worldid, efcid]                                          <L 6058>
                var_53 = wp::address(var_efc_id_in, var_0, var_1);
                var_56 = wp::load(var_53, var_efc_id_in, var_55);
                var_54 = wp::copy(var_56);
                // adr = contact_efc_address_in[conid, 0]                                     <L 6059>
                var_58 = wp::address(var_contact_efc_address_in, var_54, var_57);
                var_61 = wp::load(var_58, var_contact_efc_address_in, var_60);
                var_59 = wp::copy(var_61);
                // dim = contact_dim_in[conid]                                                <L 6060>
                var_62 = wp::address(var_contact_dim_in, var_54);
                var_65 = wp::load(var_62, var_contact_dim_in, var_64);
                var_63 = wp::copy(var_65);
                // friction = contact_friction_in[conid]                                      <L 6061>
                var_66 = wp::address(var_contact_friction_in, var_54);
                var_69 = wp::load(var_66, var_contact_friction_in, var_68);
                var_67 = wp::copy(var_69);
                // mu = friction[0] * opt_impratio_invsqrt[worldid % opt_impratio_invsqrt.shape[0]]       <L 6062>
                var_71 = wp::extract(var_67, var_70);
                var_72 = &(var_opt_impratio_invsqrt.shape);
                var_75 = wp::load(var_72);
                var_74 = wp::extract(var_75, var_73);
                var_76 = wp::mod(var_0, var_74);
                var_77 = wp::address(var_opt_impratio_invsqrt, var_76);
                var_80 = wp::load(var_77, var_opt_impratio_invsqrt, var_79);
                var_78 = wp::mul(var_71, var_80);
                // N = math.safe_div(efc_force_in[worldid, adr], mu)                          <L 6065>
                var_81 = wp::address(var_efc_force_in, var_0, var_59);
                var_84 = wp::load(var_81, var_efc_force_in, var_83);
                var_82 = safe_div_0(var_84, var_78);
                // T = float(0.0)                                                             <L 6066>
                var_86 = wp::float(var_85);
                // for j in range(1, dim):                                                    <L 6067>
                var_88 = wp::range(var_87, var_63);
                start_for_1:;
                    if (iter_cmp(var_88) == 0) goto end_for_1;
                    var_89 = wp::iter_next(var_88);
                    // if adr + j < nefc:                                                     <L 6068>
                    var_90 = wp::add(var_59, var_89);
                    var_91 = (var_90 < var_3);
                    if (var_91) {
                        // fj = math.safe_div(efc_force_in[worldid, adr + j], friction[j - 1])       <L 6069>
                        var_92 = wp::add(var_59, var_89);
                        var_93 = wp::address(var_efc_force_in, var_0, var_92);
                        var_95 = wp::sub(var_89, var_94);
                        var_96 = wp::extract(var_67, var_95);
                        var_99 = wp::load(var_93, var_efc_force_in, var_98);
                        var_97 = safe_div_0(var_99, var_96);
                        // T += fj * fj                                                       <L 6070>
                        var_100 = wp::mul(var_97, var_97);
                        var_101 = wp::add(var_86, var_100);
                    }
                    var_102 = wp::where(var_91, var_101, var_86);
                    wp::assign(var_86, var_102);
                    goto start_for_1;
                end_for_1:;
                // T = wp.sqrt(T)                                                             <L 6071>
                var_103 = wp::sqrt(var_86);
                // state = int(types.ConstraintState.CONE)                                    <L 6073>
                var_106 = wp::int(var_105);
                // if mu * N >= T:                                                            <L 6074>
                var_107 = wp::mul(var_78, var_82);
                var_108 = (var_107 >= var_103);
                if (var_108) {
                    // state = int(types.ConstraintState.SATISFIED)                           <L 6075>
                    var_111 = wp::int(var_110);
                }
                else {
                    // elif N + mu * T <= 0.0:                                                <L 6076>
                    var_112 = wp::mul(var_78, var_103);
                    var_113 = wp::add(var_82, var_112);
                    var_115 = (var_113 <= var_114);
                    if (var_115) {
                        // state = int(types.ConstraintState.QUADRATIC)                       <L 6077>
                        var_118 = wp::int(var_117);
                    }
                    var_119 = wp::where(var_115, var_118, var_106);
                }
                var_120 = wp::where(var_108, var_111, var_119);
            }
            else {
                // elif force <= 0.0:                                                         <L 6078>
                var_122 = (var_12 <= var_121);
                if (var_122) {
                    // state = int(types.ConstraintState.SATISFIED)                           <L 6079>
                    var_125 = wp::int(var_124);
                }
                var_126 = wp::where(var_122, var_125, var_17);
            }
            var_127 = wp::where(var_52, var_120, var_126);
        }
        var_128 = wp::where(var_25, var_48, var_127);
    }
    var_129 = wp::where(var_21, var_24, var_128);
    // efc_state_out[worldid, efcid] = state                                                  <L 6081>
    wp::array_store(var_efc_state_out, var_0, var_1, var_129);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _noslip_state_ac96cbb2_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__noslip_state_ac96cbb2 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _noslip_state_ac96cbb2_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _noslip_state_ac96cbb2_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _noslip_state_ac96cbb2_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__noslip_state_ac96cbb2 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _noslip_state_ac96cbb2_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _noslip_state_ac96cbb2_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__noslip_state_ac96cbb2 *_wp_args)
{
    _noslip_state_ac96cbb2_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__padding_h_df4cdf7e {
    wp::int32 nv;
    wp::array_t<bool> ctx_done_in;
    wp::array_t<wp::float32> ctx_h_out;
};


template <bool wp_linear_contiguous>
static void _padding_h_df4cdf7e_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__padding_h_df4cdf7e *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_nv = _wp_args->nv;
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
    wp::int32 var_7;
    const wp::float32 var_8 = 1.0;
    //---------
    // forward
    // def _padding_h(nv: int, ctx_done_in: wp.array[bool], ctx_h_out: wp.array3d[float]):       <L 3478>
    // worldid, elementid = wp.tid()                                                          <L 3479>
    builtin_tid2d(var_0, var_1);
    // if ctx_done_in[worldid]:                                                               <L 3481>
    var_2 = wp::address(var_ctx_done_in, var_0);
    var_4 = wp::load(var_2, var_ctx_done_in, var_3);
    if (var_4) {
        // return                                                                             <L 3482>
        return;
    }
    var_6 = wp::load(var_2, var_ctx_done_in, var_5);
    // dofid = nv + elementid                                                                 <L 3484>
    var_7 = wp::add(var_nv, var_1);
    // ctx_h_out[worldid, dofid, dofid] = 1.0                                                 <L 3485>
    wp::array_store(var_ctx_h_out, var_0, var_7, var_7, var_8);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _padding_h_df4cdf7e_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__padding_h_df4cdf7e *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _padding_h_df4cdf7e_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _padding_h_df4cdf7e_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _padding_h_df4cdf7e_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__padding_h_df4cdf7e *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _padding_h_df4cdf7e_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _padding_h_df4cdf7e_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__padding_h_df4cdf7e *_wp_args)
{
    _padding_h_df4cdf7e_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__linesearch_zero_jv_ef61d94f {
    wp::array_t<wp::int32> nefc_in;
    wp::array_t<bool> skip_in;
    wp::array_t<wp::float32> ctx_jv_out;
};


template <bool wp_linear_contiguous>
static void _linesearch_zero_jv_ef61d94f_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__linesearch_zero_jv_ef61d94f *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_nefc_in = _wp_args->nefc_in;
    wp::array_t<bool> var_skip_in = _wp_args->skip_in;
    wp::array_t<wp::float32> var_ctx_jv_out = _wp_args->ctx_jv_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    bool var_3;
    const wp::int32 var_4 = 1;
    wp::int32 var_5;
    bool* var_6;
    const wp::int32 var_7 = 1;
    bool var_8;
    const wp::int32 var_9 = 1;
    bool var_10;
    const wp::float32 var_11 = 0.0;
    //---------
    // forward
    // def _linesearch_zero_jv(                                                               <L 1570>
    // worldid, efcid = wp.tid()                                                              <L 1578>
    builtin_tid2d(var_0, var_1);
    // if efcid >= nefc_in[worldid]:                                                          <L 1580>
    var_2 = wp::address(var_nefc_in, var_0);
    var_5 = wp::load(var_2, var_nefc_in, var_4);
    var_3 = (var_1 >= var_5);
    if (var_3) {
        // return                                                                             <L 1581>
        return;
    }
    // if skip_in[worldid]:                                                                   <L 1583>
    var_6 = wp::address(var_skip_in, var_0);
    var_8 = wp::load(var_6, var_skip_in, var_7);
    if (var_8) {
        // return                                                                             <L 1584>
        return;
    }
    var_10 = wp::load(var_6, var_skip_in, var_9);
    // ctx_jv_out[worldid, efcid] = 0.0                                                       <L 1586>
    wp::array_store(var_ctx_jv_out, var_0, var_1, var_11);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _linesearch_zero_jv_ef61d94f_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__linesearch_zero_jv_ef61d94f *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _linesearch_zero_jv_ef61d94f_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _linesearch_zero_jv_ef61d94f_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _linesearch_zero_jv_ef61d94f_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__linesearch_zero_jv_ef61d94f *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _linesearch_zero_jv_ef61d94f_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _linesearch_zero_jv_ef61d94f_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__linesearch_zero_jv_ef61d94f *_wp_args)
{
    _linesearch_zero_jv_ef61d94f_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__mul_m_sparse_compact_fbf15af2 {
    wp::array_t<wp::int32> M_mulm_rowadr;
    wp::array_t<wp::int32> M_mulm_col;
    wp::array_t<wp::int32> M_mulm_madr;
    wp::array_t<wp::float32> M_in;
    wp::array_t<wp::int32> dof_cdof_in;
    wp::array_t<wp::int32> cdof_dof_in;
    wp::array_t<wp::float32> vec;
    wp::array_t<bool> skip;
    wp::array_t<wp::float32> res;
};


template <bool wp_linear_contiguous>
static void _mul_m_sparse_compact_fbf15af2_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__mul_m_sparse_compact_fbf15af2 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_M_mulm_rowadr = _wp_args->M_mulm_rowadr;
    wp::array_t<wp::int32> var_M_mulm_col = _wp_args->M_mulm_col;
    wp::array_t<wp::int32> var_M_mulm_madr = _wp_args->M_mulm_madr;
    wp::array_t<wp::float32> var_M_in = _wp_args->M_in;
    wp::array_t<wp::int32> var_dof_cdof_in = _wp_args->dof_cdof_in;
    wp::array_t<wp::int32> var_cdof_dof_in = _wp_args->cdof_dof_in;
    wp::array_t<wp::float32> var_vec = _wp_args->vec;
    wp::array_t<bool> var_skip = _wp_args->skip;
    wp::array_t<wp::float32> var_res = _wp_args->res;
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
    const wp::int32 var_9 = 2;
    wp::int32 var_10;
    const wp::int32 var_11 = 0;
    bool var_12;
    const wp::float32 var_13 = 0.0;
    const wp::float32 var_14 = 0.0;
    wp::float32 var_15;
    wp::int32* var_16;
    wp::int32 var_17;
    const wp::int32 var_18 = 1;
    wp::int32 var_19;
    const wp::int32 var_20 = 1;
    wp::int32 var_21;
    wp::int32* var_22;
    wp::int32 var_23;
    const wp::int32 var_24 = 1;
    wp::int32 var_25;
    wp::range_t var_26;
    wp::int32 var_27;
    wp::int32* var_28;
    const wp::int32 var_29 = 1;
    wp::int32 var_30;
    wp::int32* var_31;
    wp::int32 var_32;
    const wp::int32 var_33 = 2;
    wp::int32 var_34;
    const wp::int32 var_35 = 0;
    bool var_36;
    wp::int32* var_37;
    const wp::int32 var_38 = 1;
    wp::int32 var_39;
    wp::float32* var_40;
    wp::float32* var_41;
    wp::float32 var_42;
    const wp::int32 var_43 = 2;
    wp::float32 var_44;
    const wp::int32 var_45 = 2;
    wp::float32 var_46;
    wp::float32 var_47;
    wp::float32 var_48;
    //---------
    // forward
    // def _mul_m_sparse_compact(                                                             <L 4750>
    // worldid, ci = wp.tid()                                                                 <L 4766>
    builtin_tid2d(var_0, var_1);
    // if skip[worldid]:                                                                      <L 4768>
    var_2 = wp::address(var_skip, var_0);
    var_4 = wp::load(var_2, var_skip, var_3);
    if (var_4) {
        // return                                                                             <L 4769>
        return;
    }
    var_6 = wp::load(var_2, var_skip, var_5);
    // dof = cdof_dof_in[worldid, ci]                                                         <L 4771>
    var_7 = wp::address(var_cdof_dof_in, var_0, var_1);
    var_10 = wp::load(var_7, var_cdof_dof_in, var_9);
    var_8 = wp::copy(var_10);
    // if dof < 0:                                                                            <L 4772>
    var_12 = (var_8 < var_11);
    if (var_12) {
        // res[worldid, ci] = 0.0                                                             <L 4773>
        wp::array_store(var_res, var_0, var_1, var_13);
        // return                                                                             <L 4774>
        return;
    }
    // acc = float(0.0)                                                                       <L 4776>
    var_15 = wp::float(var_14);
    // start = M_mulm_rowadr[dof]                                                             <L 4777>
    var_16 = wp::address(var_M_mulm_rowadr, var_8);
    var_19 = wp::load(var_16, var_M_mulm_rowadr, var_18);
    var_17 = wp::copy(var_19);
    // end = M_mulm_rowadr[dof + 1]                                                           <L 4778>
    var_21 = wp::add(var_8, var_20);
    var_22 = wp::address(var_M_mulm_rowadr, var_21);
    var_25 = wp::load(var_22, var_M_mulm_rowadr, var_24);
    var_23 = wp::copy(var_25);
    // for k in range(start, end):                                                            <L 4779>
    var_26 = wp::range(var_17, var_23);
    start_for_2:;
        if (iter_cmp(var_26) == 0) goto end_for_2;
        var_27 = wp::iter_next(var_26);
        // cj = dof_cdof_in[worldid, M_mulm_col[k]]                                           <L 4782>
        var_28 = wp::address(var_M_mulm_col, var_27);
        var_30 = wp::load(var_28, var_M_mulm_col, var_29);
        var_31 = wp::address(var_dof_cdof_in, var_0, var_30);
        var_34 = wp::load(var_31, var_dof_cdof_in, var_33);
        var_32 = wp::copy(var_34);
        // if cj >= 0:                                                                        <L 4783>
        var_36 = (var_32 >= var_35);
        if (var_36) {
            // acc += M_in[worldid, M_mulm_madr[k]] * vec[worldid, cj]                        <L 4784>
            var_37 = wp::address(var_M_mulm_madr, var_27);
            var_39 = wp::load(var_37, var_M_mulm_madr, var_38);
            var_40 = wp::address(var_M_in, var_0, var_39);
            var_41 = wp::address(var_vec, var_0, var_32);
            var_44 = wp::load(var_40, var_M_in, var_43);
            var_46 = wp::load(var_41, var_vec, var_45);
            var_42 = wp::mul(var_44, var_46);
            var_47 = wp::add(var_15, var_42);
        }
        var_48 = wp::where(var_36, var_47, var_15);
        wp::assign(var_15, var_48);
        goto start_for_2;
    end_for_2:;
    // res[worldid, ci] = acc                                                                 <L 4785>
    wp::array_store(var_res, var_0, var_1, var_15);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _mul_m_sparse_compact_fbf15af2_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__mul_m_sparse_compact_fbf15af2 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _mul_m_sparse_compact_fbf15af2_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _mul_m_sparse_compact_fbf15af2_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _mul_m_sparse_compact_fbf15af2_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__mul_m_sparse_compact_fbf15af2 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _mul_m_sparse_compact_fbf15af2_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _mul_m_sparse_compact_fbf15af2_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__mul_m_sparse_compact_fbf15af2 *_wp_args)
{
    _mul_m_sparse_compact_fbf15af2_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

