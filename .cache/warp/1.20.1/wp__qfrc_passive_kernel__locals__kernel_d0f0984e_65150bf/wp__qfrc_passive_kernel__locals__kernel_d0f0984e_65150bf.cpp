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

struct wp_args__qfrc_passive_kernel__locals__kernel_d84f5901 {
    wp::array_t<wp::int32> jnt_actgravcomp;
    wp::array_t<wp::int32> dof_jntid;
    wp::array_t<wp::float32> qfrc_spring_in;
    wp::array_t<wp::float32> qfrc_damper_in;
    wp::array_t<wp::float32> qfrc_gravcomp_in;
    wp::array_t<wp::float32> qfrc_fluid_in;
    wp::array_t<wp::float32> qfrc_adhesion_in;
    wp::array_t<wp::float32> qfrc_passive_out;
};


template <bool wp_linear_contiguous>
static void _qfrc_passive_kernel__locals__kernel_d84f5901_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__qfrc_passive_kernel__locals__kernel_d84f5901 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_jnt_actgravcomp = _wp_args->jnt_actgravcomp;
    wp::array_t<wp::int32> var_dof_jntid = _wp_args->dof_jntid;
    wp::array_t<wp::float32> var_qfrc_spring_in = _wp_args->qfrc_spring_in;
    wp::array_t<wp::float32> var_qfrc_damper_in = _wp_args->qfrc_damper_in;
    wp::array_t<wp::float32> var_qfrc_gravcomp_in = _wp_args->qfrc_gravcomp_in;
    wp::array_t<wp::float32> var_qfrc_fluid_in = _wp_args->qfrc_fluid_in;
    wp::array_t<wp::float32> var_qfrc_adhesion_in = _wp_args->qfrc_adhesion_in;
    wp::array_t<wp::float32> var_qfrc_passive_out = _wp_args->qfrc_passive_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::float32* var_2;
    wp::float32 var_3;
    const wp::int32 var_4 = 2;
    wp::float32 var_5;
    wp::float32* var_6;
    wp::float32 var_7;
    const wp::int32 var_8 = 2;
    wp::float32 var_9;
    const bool var_10 = true;
    wp::int32* var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    wp::int32* var_14;
    bool var_15;
    const wp::int32 var_16 = 1;
    wp::int32 var_17;
    wp::float32* var_18;
    wp::float32 var_19;
    const wp::int32 var_20 = 2;
    wp::float32 var_21;
    wp::float32 var_22;
    const bool var_23 = false;
    const bool var_24 = false;
    //---------
    // forward
    // def kernel(                                                                            <L 820>
    // worldid, dofid = wp.tid()                                                              <L 833>
    builtin_tid2d(var_0, var_1);
    // qfrc_passive = qfrc_spring_in[worldid, dofid]                                          <L 834>
    var_2 = wp::address(var_qfrc_spring_in, var_0, var_1);
    var_5 = wp::load(var_2, var_qfrc_spring_in, var_4);
    var_3 = wp::copy(var_5);
    // qfrc_passive += qfrc_damper_in[worldid, dofid]                                         <L 835>
    var_6 = wp::address(var_qfrc_damper_in, var_0, var_1);
    var_9 = wp::load(var_6, var_qfrc_damper_in, var_8);
    var_7 = wp::add(var_3, var_9);
    // if wp.static(gravity_enabled):                                                         <L 838>
    // if not jnt_actgravcomp[dof_jntid[dofid]]:                                              <L 839>
    var_11 = wp::address(var_dof_jntid, var_1);
    var_13 = wp::load(var_11, var_dof_jntid, var_12);
    var_14 = wp::address(var_jnt_actgravcomp, var_13);
    var_17 = wp::load(var_14, var_jnt_actgravcomp, var_16);
    var_15 = wp::unot(var_17);
    if (var_15) {
        // qfrc_passive += qfrc_gravcomp_in[worldid, dofid]                                   <L 840>
        var_18 = wp::address(var_qfrc_gravcomp_in, var_0, var_1);
        var_21 = wp::load(var_18, var_qfrc_gravcomp_in, var_20);
        var_19 = wp::add(var_7, var_21);
    }
    var_22 = wp::where(var_15, var_19, var_7);
    // if wp.static(has_fluid):                                                               <L 843>
    // if wp.static(flg_adhesion):                                                            <L 847>
    // qfrc_passive_out[worldid, dofid] = qfrc_passive                                        <L 850>
    wp::array_store(var_qfrc_passive_out, var_0, var_1, var_22);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _qfrc_passive_kernel__locals__kernel_d84f5901_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__qfrc_passive_kernel__locals__kernel_d84f5901 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _qfrc_passive_kernel__locals__kernel_d84f5901_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _qfrc_passive_kernel__locals__kernel_d84f5901_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _qfrc_passive_kernel__locals__kernel_d84f5901_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__qfrc_passive_kernel__locals__kernel_d84f5901 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _qfrc_passive_kernel__locals__kernel_d84f5901_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _qfrc_passive_kernel__locals__kernel_d84f5901_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__qfrc_passive_kernel__locals__kernel_d84f5901 *_wp_args)
{
    _qfrc_passive_kernel__locals__kernel_d84f5901_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

