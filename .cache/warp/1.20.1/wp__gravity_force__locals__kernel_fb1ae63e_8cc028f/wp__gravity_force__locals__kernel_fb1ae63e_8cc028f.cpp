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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1204
static void jac_dof_0(
    wp::array_t<wp::int32> var_body_parentid,
    wp::array_t<wp::int32> var_body_rootid,
    wp::array_t<wp::int32> var_dof_bodyid,
    wp::array_t<wp::int32> var_body_isdofancestor,
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in,
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in,
    wp::vec_t<3, wp::float32> var_point,
    wp::int32 var_bodyid,
    wp::int32 var_dofid,
    wp::int32 var_worldid,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1)
{
    //---------
    // primal vars
    wp::int32* var_0;
    const wp::int32 var_1 = 0;
    bool var_2;
    const wp::int32 var_3 = 2;
    wp::int32 var_4;
    const wp::float32 var_5 = 0.0;
    wp::vec_t<3, wp::float32> var_6;
    const wp::float32 var_7 = 0.0;
    wp::vec_t<3, wp::float32> var_8;
    wp::int32* var_9;
    const wp::int32 var_10 = 1;
    wp::int32 var_11;
    wp::vec_t<3, wp::float32>* var_12;
    wp::vec_t<3, wp::float32> var_13;
    const wp::int32 var_14 = 2;
    wp::vec_t<3, wp::float32> var_15;
    wp::vec_t<3, wp::float32> var_16;
    wp::vec_t<6, wp::float32>* var_17;
    wp::vec_t<6, wp::float32> var_18;
    const wp::int32 var_19 = 2;
    wp::vec_t<6, wp::float32> var_20;
    wp::vec_t<3, wp::float32> var_21;
    wp::vec_t<3, wp::float32> var_22;
    wp::vec_t<3, wp::float32> var_23;
    wp::vec_t<3, wp::float32> var_24;
    wp::vec_t<3, wp::float32> var_25;
    //---------
    // forward
    // def jac_dof(                                                                           <L 1205>
    // if body_isdofancestor[bodyid, dofid] == 0:                                             <L 1220>
    var_0 = wp::address(var_body_isdofancestor, var_bodyid, var_dofid);
    var_4 = wp::load(var_0, var_body_isdofancestor, var_3);
    var_2 = (var_4 == var_1);
    if (var_2) {
        // return wp.vec3(0.0), wp.vec3(0.0)                                                  <L 1221>
        var_6 = wp::vec_t<3, wp::float32>(var_5);
        var_8 = wp::vec_t<3, wp::float32>(var_7);
        ret_0 = var_6;
        ret_1 = var_8;
        return;
    }
    // offset = point - wp.vec3(subtree_com_in[worldid, body_rootid[bodyid]])                 <L 1223>
    var_9 = wp::address(var_body_rootid, var_bodyid);
    var_11 = wp::load(var_9, var_body_rootid, var_10);
    var_12 = wp::address(var_subtree_com_in, var_worldid, var_11);
    var_15 = wp::load(var_12, var_subtree_com_in, var_14);
    var_13 = wp::vec_t<3, wp::float32>(var_15);
    var_16 = wp::sub(var_point, var_13);
    // cdof = cdof_in[worldid, dofid]                                                         <L 1225>
    var_17 = wp::address(var_cdof_in, var_worldid, var_dofid);
    var_20 = wp::load(var_17, var_cdof_in, var_19);
    var_18 = wp::copy(var_20);
    // cdof_ang = wp.spatial_top(cdof)                                                        <L 1226>
    var_21 = wp::spatial_top(var_18);
    // cdof_lin = wp.spatial_bottom(cdof)                                                     <L 1227>
    var_22 = wp::spatial_bottom(var_18);
    // jacp = cdof_lin + wp.cross(cdof_ang, offset)                                           <L 1229>
    var_23 = wp::cross(var_21, var_16);
    var_24 = wp::add(var_22, var_23);
    // jacr = cdof_ang                                                                        <L 1230>
    var_25 = wp::copy(var_21);
    // return jacp, jacr                                                                      <L 1232>
    ret_0 = var_24;
    ret_1 = var_25;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1204
static void adj_jac_dof_0(
    wp::array_t<wp::int32> var_body_parentid,
    wp::array_t<wp::int32> var_body_rootid,
    wp::array_t<wp::int32> var_dof_bodyid,
    wp::array_t<wp::int32> var_body_isdofancestor,
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in,
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in,
    wp::vec_t<3, wp::float32> var_point,
    wp::int32 var_bodyid,
    wp::int32 var_dofid,
    wp::int32 var_worldid,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::array_t<wp::int32> & adj_body_parentid,
    wp::array_t<wp::int32> & adj_body_rootid,
    wp::array_t<wp::int32> & adj_dof_bodyid,
    wp::array_t<wp::int32> & adj_body_isdofancestor,
    wp::array_t<wp::vec_t<3, wp::float32>> & adj_subtree_com_in,
    wp::array_t<wp::vec_t<6, wp::float32>> & adj_cdof_in,
    wp::vec_t<3, wp::float32> & adj_point,
    wp::int32 & adj_bodyid,
    wp::int32 & adj_dofid,
    wp::int32 & adj_worldid,
    wp::vec_t<3, wp::float32> & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args__gravity_force__locals__kernel_68d57a31 {
    wp::array_t<wp::vec_t<3, wp::float32>> opt_gravity;
    wp::array_t<wp::int32> body_parentid;
    wp::array_t<wp::int32> body_rootid;
    wp::array_t<wp::float32> body_mass;
    wp::array_t<wp::float32> body_gravcomp;
    wp::array_t<wp::int32> dof_bodyid;
    wp::array_t<wp::int32> body_isdofancestor;
    wp::array_t<wp::vec_t<3, wp::float32>> xipos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_in;
    wp::array_t<wp::float32> qfrc_gravcomp_out;
};


template <bool wp_linear_contiguous>
static void _gravity_force__locals__kernel_68d57a31_cpu_kernel_forward(
    wp::launch_bounds_t<3> dim,
    size_t task_index,
    wp_args__gravity_force__locals__kernel_68d57a31 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::vec_t<3, wp::float32>> var_opt_gravity = _wp_args->opt_gravity;
    wp::array_t<wp::int32> var_body_parentid = _wp_args->body_parentid;
    wp::array_t<wp::int32> var_body_rootid = _wp_args->body_rootid;
    wp::array_t<wp::float32> var_body_mass = _wp_args->body_mass;
    wp::array_t<wp::float32> var_body_gravcomp = _wp_args->body_gravcomp;
    wp::array_t<wp::int32> var_dof_bodyid = _wp_args->dof_bodyid;
    wp::array_t<wp::int32> var_body_isdofancestor = _wp_args->body_isdofancestor;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xipos_in = _wp_args->xipos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in = _wp_args->cdof_in;
    wp::array_t<wp::float32> var_qfrc_gravcomp_out = _wp_args->qfrc_gravcomp_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32 var_2;
    const wp::int32 var_3 = 1;
    wp::int32 var_4;
    wp::shape_t* var_5;
    const wp::int32 var_6 = 0;
    wp::int32 var_7;
    wp::shape_t var_8;
    wp::int32 var_9;
    wp::float32* var_10;
    wp::float32 var_11;
    const wp::int32 var_12 = 2;
    wp::float32 var_13;
    wp::shape_t* var_14;
    const wp::int32 var_15 = 0;
    wp::int32 var_16;
    wp::shape_t var_17;
    wp::int32 var_18;
    wp::vec_t<3, wp::float32>* var_19;
    wp::vec_t<3, wp::float32> var_20;
    const wp::int32 var_21 = 1;
    wp::vec_t<3, wp::float32> var_22;
    wp::float32 var_23;
    wp::vec_t<3, wp::float32> var_24;
    wp::shape_t* var_25;
    const wp::int32 var_26 = 0;
    wp::int32 var_27;
    wp::shape_t var_28;
    wp::int32 var_29;
    wp::float32* var_30;
    wp::vec_t<3, wp::float32> var_31;
    const wp::int32 var_32 = 2;
    wp::float32 var_33;
    wp::vec_t<3, wp::float32> var_34;
    wp::vec_t<3, wp::float32>* var_35;
    wp::vec_t<3, wp::float32> var_36;
    const wp::int32 var_37 = 2;
    wp::vec_t<3, wp::float32> var_38;
    wp::vec_t<3, wp::float32> var_39;
    wp::vec_t<3, wp::float32> var_40;
    wp::array_t<wp::float32> var_41;
    wp::float32 var_42;
    wp::float32 var_43;
    //---------
    // forward
    // def kernel(                                                                            <L 415>
    // worldid, bodyid, dofid = wp.tid()                                                      <L 431>
    builtin_tid3d(var_0, var_1, var_2);
    // bodyid += 1  # skip world body                                                         <L 432>
    var_4 = wp::add(var_1, var_3);
    // gravcomp = body_gravcomp[worldid % body_gravcomp.shape[0], bodyid]                     <L 433>
    var_5 = &(var_body_gravcomp.shape);
    var_8 = wp::load(var_5);
    var_7 = wp::extract(var_8, var_6);
    var_9 = wp::mod(var_0, var_7);
    var_10 = wp::address(var_body_gravcomp, var_9, var_4);
    var_13 = wp::load(var_10, var_body_gravcomp, var_12);
    var_11 = wp::copy(var_13);
    // gravity = opt_gravity[worldid % opt_gravity.shape[0]]                                  <L 434>
    var_14 = &(var_opt_gravity.shape);
    var_17 = wp::load(var_14);
    var_16 = wp::extract(var_17, var_15);
    var_18 = wp::mod(var_0, var_16);
    var_19 = wp::address(var_opt_gravity, var_18);
    var_22 = wp::load(var_19, var_opt_gravity, var_21);
    var_20 = wp::copy(var_22);
    // if gravcomp:                                                                           <L 436>
    var_23 = wp::copy(var_11);
    if (var_23) {
        // force = -gravity * body_mass[worldid % body_mass.shape[0], bodyid] * gravcomp       <L 437>
        var_24 = wp::neg(var_20);
        var_25 = &(var_body_mass.shape);
        var_28 = wp::load(var_25);
        var_27 = wp::extract(var_28, var_26);
        var_29 = wp::mod(var_0, var_27);
        var_30 = wp::address(var_body_mass, var_29, var_4);
        var_33 = wp::load(var_30, var_body_mass, var_32);
        var_31 = wp::mul(var_24, var_33);
        var_34 = wp::mul(var_31, var_11);
        // pos = xipos_in[worldid, bodyid]                                                    <L 438>
        var_35 = wp::address(var_xipos_in, var_0, var_4);
        var_38 = wp::load(var_35, var_xipos_in, var_37);
        var_36 = wp::copy(var_38);
        // jac, _ = support.jac_dof(                                                          <L 439>
        // body_parentid,                                                                     <L 440>
        // body_rootid,                                                                       <L 441>
        // dof_bodyid,                                                                        <L 442>
        // body_isdofancestor,                                                                <L 443>
        // subtree_com_in,                                                                    <L 444>
        // cdof_in,                                                                           <L 445>
        // pos,                                                                               <L 446>
        // bodyid,                                                                            <L 447>
        // dofid,                                                                             <L 448>
        // worldid,                                                                           <L 449>
        jac_dof_0(var_body_parentid, var_body_rootid, var_dof_bodyid, var_body_isdofancestor, var_subtree_com_in, var_cdof_in, var_36, var_4, var_2, var_0, var_39, var_40);
        // wp.atomic_add(qfrc_gravcomp_out[worldid], dofid, wp.dot(jac, force))               <L 452>
        var_41 = wp::view(var_qfrc_gravcomp_out, var_0);
        var_42 = wp::dot(var_39, var_34);
        var_43 = wp::atomic_add(var_41, var_2, var_42);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _gravity_force__locals__kernel_68d57a31_cpu_forward_tasks(
    wp::launch_bounds_t<3> *dim,
    wp_args__gravity_force__locals__kernel_68d57a31 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _gravity_force__locals__kernel_68d57a31_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _gravity_force__locals__kernel_68d57a31_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _gravity_force__locals__kernel_68d57a31_cpu_forward_dispatch(
    wp::launch_bounds_t<3> *dim,
    wp_args__gravity_force__locals__kernel_68d57a31 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _gravity_force__locals__kernel_68d57a31_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _gravity_force__locals__kernel_68d57a31_cpu_forward(
    wp::launch_bounds_t<3> *dim,
    wp_args__gravity_force__locals__kernel_68d57a31 *_wp_args)
{
    _gravity_force__locals__kernel_68d57a31_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

