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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1025
static wp::vec_t<6, wp::float32> _decode_pyramid_0(
    wp::int32 var_njmax_in,
    wp::array_t<wp::float32> var_pyramid,
    wp::int32 var_efc_address,
    wp::vec_t<5, wp::float32> var_mu,
    wp::int32 var_condim)
{
    //---------
    // primal vars
    wp::vec_t<6, wp::float32> var_0;
    const wp::int32 var_1 = 1;
    bool var_2;
    wp::float32* var_3;
    wp::float32 var_4;
    const wp::int32 var_5 = 1;
    wp::float32 var_6;
    const wp::int32 var_7 = 0;
    const wp::float32 var_8 = 0.0;
    wp::float32 var_9;
    const wp::int32 var_10 = 0;
    const wp::int32 var_11 = 1;
    wp::int32 var_12;
    wp::range_t var_13;
    wp::int32 var_14;
    const wp::int32 var_15 = 2;
    wp::int32 var_16;
    wp::int32 var_17;
    bool var_18;
    wp::float32* var_19;
    wp::float32 var_20;
    const wp::int32 var_21 = 1;
    wp::float32 var_22;
    const wp::float32 var_23 = 0.0;
    wp::float32 var_24;
    const wp::int32 var_25 = 1;
    wp::int32 var_26;
    bool var_27;
    const wp::int32 var_28 = 1;
    wp::int32 var_29;
    wp::float32* var_30;
    wp::float32 var_31;
    const wp::int32 var_32 = 1;
    wp::float32 var_33;
    const wp::float32 var_34 = 0.0;
    wp::float32 var_35;
    const wp::int32 var_36 = 0;
    wp::float32 var_37;
    wp::float32 var_38;
    wp::float32 var_39;
    wp::float32 var_40;
    const wp::int32 var_41 = 1;
    wp::int32 var_42;
    //---------
    // forward
    // def _decode_pyramid(njmax_in: int, pyramid: wp.array[float], efc_address: int, mu: vec5, condim: int) -> wp.spatial_vector:       <L 1026>
    // force = wp.spatial_vector()                                                            <L 1028>
    var_0 = wp::vec_t<6, wp::float32>();
    // if condim == 1:                                                                        <L 1030>
    var_2 = (var_condim == var_1);
    if (var_2) {
        // force[0] = pyramid[efc_address]                                                    <L 1031>
        var_3 = wp::address(var_pyramid, var_efc_address);
        var_6 = wp::load(var_3, var_pyramid, var_5);
        var_4 = wp::copy(var_6);
        wp::assign_inplace(var_0, var_7, var_4);
        // return force                                                                       <L 1032>
        return var_0;
    }
    // force[0] = float(0.0)                                                                  <L 1034>
    var_9 = wp::float(var_8);
    wp::assign_inplace(var_0, var_10, var_9);
    // for i in range(condim - 1):                                                            <L 1035>
    var_12 = wp::sub(var_condim, var_11);
    var_13 = wp::range(var_12);
    start_for_1:;
        if (iter_cmp(var_13) == 0) goto end_for_1;
        var_14 = wp::iter_next(var_13);
        // adr = 2 * i + efc_address                                                          <L 1036>
        var_16 = wp::mul(var_15, var_14);
        var_17 = wp::add(var_16, var_efc_address);
        // if adr < njmax_in:                                                                 <L 1037>
        var_18 = (var_17 < var_njmax_in);
        if (var_18) {
            // dir1 = pyramid[adr]                                                            <L 1038>
            var_19 = wp::address(var_pyramid, var_17);
            var_22 = wp::load(var_19, var_pyramid, var_21);
            var_20 = wp::copy(var_22);
        }
        else {
            // dir1 = 0.0                                                                     <L 1040>
        }
        var_24 = wp::where(var_18, var_20, var_23);
        // if adr + 1 < njmax_in:                                                             <L 1041>
        var_26 = wp::add(var_17, var_25);
        var_27 = (var_26 < var_njmax_in);
        if (var_27) {
            // dir2 = pyramid[adr + 1]                                                        <L 1042>
            var_29 = wp::add(var_17, var_28);
            var_30 = wp::address(var_pyramid, var_29);
            var_33 = wp::load(var_30, var_pyramid, var_32);
            var_31 = wp::copy(var_33);
        }
        else {
            // dir2 = 0.0                                                                     <L 1044>
        }
        var_35 = wp::where(var_27, var_31, var_34);
        // force[0] += dir1 + dir2                                                            <L 1045>
        var_37 = wp::add(var_24, var_35);
        wp::add_inplace(var_0, var_36, var_37);
        // force[i + 1] = (dir1 - dir2) * mu[i]                                               <L 1046>
        var_38 = wp::sub(var_24, var_35);
        var_39 = wp::extract(var_mu, var_14);
        var_40 = wp::mul(var_38, var_39);
        var_42 = wp::add(var_14, var_41);
        wp::assign_inplace(var_0, var_42, var_40);
        goto start_for_1;
    end_for_1:;
    // return force                                                                           <L 1048>
    return var_0;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1051
static wp::vec_t<6, wp::float32> contact_force_fn_0(
    wp::int32 var_opt_cone,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_contact_frame_in,
    wp::array_t<wp::vec_t<5, wp::float32>> var_contact_friction_in,
    wp::array_t<wp::int32> var_contact_dim_in,
    wp::array_t<wp::int32> var_contact_efc_address_in,
    wp::array_t<wp::float32> var_contact_adhesion_in,
    wp::array_t<wp::float32> var_efc_force_in,
    wp::int32 var_njmax_in,
    wp::array_t<wp::int32> var_nacon_in,
    wp::int32 var_worldid,
    wp::int32 var_contact_id,
    bool var_to_world_frame)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.0;
    const wp::float32 var_1 = 0.0;
    const wp::float32 var_2 = 0.0;
    const wp::float32 var_3 = 0.0;
    const wp::float32 var_4 = 0.0;
    const wp::float32 var_5 = 0.0;
    wp::vec_t<6, wp::float32> var_6;
    wp::int32* var_7;
    wp::int32 var_8;
    const wp::int32 var_9 = 1;
    wp::int32 var_10;
    const wp::int32 var_11 = 0;
    wp::int32* var_12;
    wp::int32 var_13;
    const wp::int32 var_14 = 2;
    wp::int32 var_15;
    bool var_16;
    const wp::int32 var_17 = 0;
    bool var_18;
    const wp::int32 var_19 = 0;
    wp::int32* var_20;
    bool var_21;
    const wp::int32 var_22 = 1;
    wp::int32 var_23;
    const wp::int32 var_24 = 0;
    bool var_25;
    const wp::int32 var_26 = 0;
    bool var_27;
    wp::array_t<wp::float32> var_28;
    wp::vec_t<5, wp::float32>* var_29;
    wp::vec_t<6, wp::float32> var_30;
    const wp::int32 var_31 = 1;
    wp::vec_t<5, wp::float32> var_32;
    wp::range_t var_33;
    wp::int32 var_34;
    wp::int32* var_35;
    bool var_36;
    const wp::int32 var_37 = 2;
    wp::int32 var_38;
    wp::int32* var_39;
    const wp::int32 var_40 = 2;
    wp::int32 var_41;
    wp::float32* var_42;
    wp::float32 var_43;
    const wp::int32 var_44 = 2;
    wp::float32 var_45;
    wp::vec_t<6, wp::float32> var_46;
    const wp::int32 var_47 = 0;
    wp::float32* var_48;
    const wp::int32 var_49 = 1;
    wp::float32 var_50;
    wp::vec_t<6, wp::float32> var_51;
    bool var_52;
    wp::vec_t<3, wp::float32> var_53;
    wp::mat_t<3, 3, wp::float32>* var_54;
    wp::vec_t<3, wp::float32> var_55;
    const wp::int32 var_56 = 1;
    wp::mat_t<3, 3, wp::float32> var_57;
    wp::vec_t<3, wp::float32> var_58;
    wp::mat_t<3, 3, wp::float32>* var_59;
    wp::vec_t<3, wp::float32> var_60;
    const wp::int32 var_61 = 1;
    wp::mat_t<3, 3, wp::float32> var_62;
    wp::vec_t<6, wp::float32> var_63;
    wp::vec_t<6, wp::float32> var_64;
    //---------
    // forward
    // def contact_force_fn(                                                                  <L 1052>
    // force = wp.spatial_vector(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)                                <L 1070>
    var_6 = wp::vec_t<6, wp::float32>({var_0, var_1, var_2, var_3, var_4, var_5});
    // condim = contact_dim_in[contact_id]                                                    <L 1071>
    var_7 = wp::address(var_contact_dim_in, var_contact_id);
    var_10 = wp::load(var_7, var_contact_dim_in, var_9);
    var_8 = wp::copy(var_10);
    // efc_address = contact_efc_address_in[contact_id, 0]                                    <L 1072>
    var_12 = wp::address(var_contact_efc_address_in, var_contact_id, var_11);
    var_15 = wp::load(var_12, var_contact_efc_address_in, var_14);
    var_13 = wp::copy(var_15);
    // if contact_id >= 0 and contact_id <= nacon_in[0] and efc_address >= 0:                 <L 1074>
    var_18 = (var_contact_id >= var_17);
    var_16 = var_18;
    if (var_16) {
        var_20 = wp::address(var_nacon_in, var_19);
        var_23 = wp::load(var_20, var_nacon_in, var_22);
        var_21 = (var_contact_id <= var_23);
        var_16 = var_16 && var_21;
    }
    if (var_16) {
        var_25 = (var_13 >= var_24);
        var_16 = var_16 && var_25;
    }
    if (var_16) {
        // if opt_cone == ConeType.PYRAMIDAL:                                                 <L 1075>
        var_27 = (var_opt_cone == var_26);
        if (var_27) {
            // force = _decode_pyramid(                                                       <L 1076>
            // njmax_in,                                                                      <L 1077>
            // efc_force_in[worldid],                                                         <L 1078>
            var_28 = wp::view(var_efc_force_in, var_worldid);
            // efc_address,                                                                   <L 1079>
            // contact_friction_in[contact_id],                                               <L 1080>
            var_29 = wp::address(var_contact_friction_in, var_contact_id);
            // condim,                                                                        <L 1081>
            var_32 = wp::load(var_29, var_contact_friction_in, var_31);
            var_30 = _decode_pyramid_0(var_njmax_in, var_28, var_13, var_32, var_8);
        }
        else {
            // for i in range(condim):                                                        <L 1084>
            var_33 = wp::range(var_8);
            start_for_0:;
                if (iter_cmp(var_33) == 0) goto end_for_0;
                var_34 = wp::iter_next(var_33);
                // if contact_efc_address_in[contact_id, i] < njmax_in:                       <L 1085>
                var_35 = wp::address(var_contact_efc_address_in, var_contact_id, var_34);
                var_38 = wp::load(var_35, var_contact_efc_address_in, var_37);
                var_36 = (var_38 < var_njmax_in);
                if (var_36) {
                    // force[i] = efc_force_in[worldid, contact_efc_address_in[contact_id, i]]       <L 1086>
                    var_39 = wp::address(var_contact_efc_address_in, var_contact_id, var_34);
                    var_41 = wp::load(var_39, var_contact_efc_address_in, var_40);
                    var_42 = wp::address(var_efc_force_in, var_worldid, var_41);
                    var_45 = wp::load(var_42, var_efc_force_in, var_44);
                    var_43 = wp::copy(var_45);
                    wp::assign_inplace(var_6, var_34, var_43);
                }
                goto start_for_0;
            end_for_0:;
        }
        var_46 = wp::where(var_27, var_30, var_6);
        // force[0] -= contact_adhesion_in[contact_id]                                        <L 1089>
        var_48 = wp::address(var_contact_adhesion_in, var_contact_id);
        var_50 = wp::load(var_48, var_contact_adhesion_in, var_49);
        wp::sub_inplace(var_46, var_47, var_50);
    }
    var_51 = wp::where(var_16, var_46, var_6);
    // if to_world_frame:                                                                     <L 1091>
    var_52 = wp::copy(var_to_world_frame);
    if (var_52) {
        // t = wp.spatial_top(force) @ contact_frame_in[contact_id]                           <L 1093>
        var_53 = wp::spatial_top(var_51);
        var_54 = wp::address(var_contact_frame_in, var_contact_id);
        var_57 = wp::load(var_54, var_contact_frame_in, var_56);
        var_55 = wp::mul(var_53, var_57);
        // b = wp.spatial_bottom(force) @ contact_frame_in[contact_id]                        <L 1094>
        var_58 = wp::spatial_bottom(var_51);
        var_59 = wp::address(var_contact_frame_in, var_contact_id);
        var_62 = wp::load(var_59, var_contact_frame_in, var_61);
        var_60 = wp::mul(var_58, var_62);
        // force = wp.spatial_vector(t, b)                                                    <L 1095>
        var_63 = wp::vec_t<6, wp::float32>(var_55, var_60);
    }
    var_64 = wp::where(var_52, var_63, var_51);
    // return force                                                                           <L 1097>
    return var_64;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1025
static void adj__decode_pyramid_0(
    wp::int32 var_njmax_in,
    wp::array_t<wp::float32> var_pyramid,
    wp::int32 var_efc_address,
    wp::vec_t<5, wp::float32> var_mu,
    wp::int32 var_condim,
    wp::int32 & adj_njmax_in,
    wp::array_t<wp::float32> & adj_pyramid,
    wp::int32 & adj_efc_address,
    wp::vec_t<5, wp::float32> & adj_mu,
    wp::int32 & adj_condim,
    wp::vec_t<6, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/support.py:1051
static void adj_contact_force_fn_0(
    wp::int32 var_opt_cone,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_contact_frame_in,
    wp::array_t<wp::vec_t<5, wp::float32>> var_contact_friction_in,
    wp::array_t<wp::int32> var_contact_dim_in,
    wp::array_t<wp::int32> var_contact_efc_address_in,
    wp::array_t<wp::float32> var_contact_adhesion_in,
    wp::array_t<wp::float32> var_efc_force_in,
    wp::int32 var_njmax_in,
    wp::array_t<wp::int32> var_nacon_in,
    wp::int32 var_worldid,
    wp::int32 var_contact_id,
    bool var_to_world_frame,
    wp::int32 & adj_opt_cone,
    wp::array_t<wp::mat_t<3, 3, wp::float32>> & adj_contact_frame_in,
    wp::array_t<wp::vec_t<5, wp::float32>> & adj_contact_friction_in,
    wp::array_t<wp::int32> & adj_contact_dim_in,
    wp::array_t<wp::int32> & adj_contact_efc_address_in,
    wp::array_t<wp::float32> & adj_contact_adhesion_in,
    wp::array_t<wp::float32> & adj_efc_force_in,
    wp::int32 & adj_njmax_in,
    wp::array_t<wp::int32> & adj_nacon_in,
    wp::int32 & adj_worldid,
    wp::int32 & adj_contact_id,
    bool & adj_to_world_frame,
    wp::vec_t<6, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args_contact_force_kernel_0710b6fa {
    wp::int32 opt_cone;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> contact_frame_in;
    wp::array_t<wp::vec_t<5, wp::float32>> contact_friction_in;
    wp::array_t<wp::int32> contact_dim_in;
    wp::array_t<wp::int32> contact_efc_address_in;
    wp::array_t<wp::int32> contact_worldid_in;
    wp::array_t<wp::float32> contact_adhesion_in;
    wp::array_t<wp::float32> efc_force_in;
    wp::int32 njmax_in;
    wp::array_t<wp::int32> nacon_in;
    wp::array_t<wp::int32> contact_ids;
    bool to_world_frame;
    wp::array_t<wp::vec_t<6, wp::float32>> out;
};


template <bool wp_linear_contiguous>
static void contact_force_kernel_0710b6fa_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args_contact_force_kernel_0710b6fa *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_opt_cone = _wp_args->opt_cone;
    wp::array_t<wp::mat_t<3, 3, wp::float32>> var_contact_frame_in = _wp_args->contact_frame_in;
    wp::array_t<wp::vec_t<5, wp::float32>> var_contact_friction_in = _wp_args->contact_friction_in;
    wp::array_t<wp::int32> var_contact_dim_in = _wp_args->contact_dim_in;
    wp::array_t<wp::int32> var_contact_efc_address_in = _wp_args->contact_efc_address_in;
    wp::array_t<wp::int32> var_contact_worldid_in = _wp_args->contact_worldid_in;
    wp::array_t<wp::float32> var_contact_adhesion_in = _wp_args->contact_adhesion_in;
    wp::array_t<wp::float32> var_efc_force_in = _wp_args->efc_force_in;
    wp::int32 var_njmax_in = _wp_args->njmax_in;
    wp::array_t<wp::int32> var_nacon_in = _wp_args->nacon_in;
    wp::array_t<wp::int32> var_contact_ids = _wp_args->contact_ids;
    bool var_to_world_frame = _wp_args->to_world_frame;
    wp::array_t<wp::vec_t<6, wp::float32>> var_out = _wp_args->out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32* var_1;
    wp::int32 var_2;
    const wp::int32 var_3 = 1;
    wp::int32 var_4;
    const wp::int32 var_5 = 0;
    wp::int32* var_6;
    bool var_7;
    const wp::int32 var_8 = 1;
    wp::int32 var_9;
    wp::int32* var_10;
    wp::int32 var_11;
    const wp::int32 var_12 = 1;
    wp::int32 var_13;
    wp::vec_t<6, wp::float32> var_14;
    //---------
    // forward
    // def contact_force_kernel(                                                              <L 1101>
    // tid = wp.tid()                                                                         <L 1120>
    var_0 = builtin_tid1d();
    // contactid = contact_ids[tid]                                                           <L 1122>
    var_1 = wp::address(var_contact_ids, var_0);
    var_4 = wp::load(var_1, var_contact_ids, var_3);
    var_2 = wp::copy(var_4);
    // if contactid >= nacon_in[0]:                                                           <L 1124>
    var_6 = wp::address(var_nacon_in, var_5);
    var_9 = wp::load(var_6, var_nacon_in, var_8);
    var_7 = (var_2 >= var_9);
    if (var_7) {
        // return                                                                             <L 1125>
        return;
    }
    // worldid = contact_worldid_in[contactid]                                                <L 1127>
    var_10 = wp::address(var_contact_worldid_in, var_2);
    var_13 = wp::load(var_10, var_contact_worldid_in, var_12);
    var_11 = wp::copy(var_13);
    // out[tid] = contact_force_fn(                                                           <L 1129>
    // opt_cone,                                                                              <L 1130>
    // contact_frame_in,                                                                      <L 1131>
    // contact_friction_in,                                                                   <L 1132>
    // contact_dim_in,                                                                        <L 1133>
    // contact_efc_address_in,                                                                <L 1134>
    // contact_adhesion_in,                                                                   <L 1135>
    // efc_force_in,                                                                          <L 1136>
    // njmax_in,                                                                              <L 1137>
    // nacon_in,                                                                              <L 1138>
    // worldid,                                                                               <L 1139>
    // contactid,                                                                             <L 1140>
    // to_world_frame,                                                                        <L 1141>
    var_14 = contact_force_fn_0(var_opt_cone, var_contact_frame_in, var_contact_friction_in, var_contact_dim_in, var_contact_efc_address_in, var_contact_adhesion_in, var_efc_force_in, var_njmax_in, var_nacon_in, var_11, var_2, var_to_world_frame);
    // out[tid] = contact_force_fn(                                                           <L 1129>
    wp::array_store(var_out, var_0, var_14);
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void contact_force_kernel_0710b6fa_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args_contact_force_kernel_0710b6fa *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            contact_force_kernel_0710b6fa_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            contact_force_kernel_0710b6fa_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void contact_force_kernel_0710b6fa_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args_contact_force_kernel_0710b6fa *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    contact_force_kernel_0710b6fa_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void contact_force_kernel_0710b6fa_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args_contact_force_kernel_0710b6fa *_wp_args)
{
    contact_force_kernel_0710b6fa_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

struct wp_args__apply_ft_9dc677d0 {
    wp::array_t<wp::int32> body_rootid;
    wp::array_t<wp::int32> dof_bodyid;
    wp::array_t<wp::int32> body_subtreenum;
    wp::array_t<wp::vec_t<3, wp::float32>> xipos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> cdof_in;
    wp::array_t<wp::vec_t<6, wp::float32>> ft_in;
    bool flg_add;
    wp::array_t<wp::float32> qfrc_out;
};


template <bool wp_linear_contiguous>
static void _apply_ft_9dc677d0_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__apply_ft_9dc677d0 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_body_rootid = _wp_args->body_rootid;
    wp::array_t<wp::int32> var_dof_bodyid = _wp_args->dof_bodyid;
    wp::array_t<wp::int32> var_body_subtreenum = _wp_args->body_subtreenum;
    wp::array_t<wp::vec_t<3, wp::float32>> var_xipos_in = _wp_args->xipos_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_subtree_com_in = _wp_args->subtree_com_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_cdof_in = _wp_args->cdof_in;
    wp::array_t<wp::vec_t<6, wp::float32>> var_ft_in = _wp_args->ft_in;
    bool var_flg_add = _wp_args->flg_add;
    wp::array_t<wp::float32> var_qfrc_out = _wp_args->qfrc_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::vec_t<6, wp::float32>* var_2;
    wp::vec_t<6, wp::float32> var_3;
    const wp::int32 var_4 = 2;
    wp::vec_t<6, wp::float32> var_5;
    const wp::int32 var_6 = 0;
    wp::float32 var_7;
    const wp::int32 var_8 = 1;
    wp::float32 var_9;
    const wp::int32 var_10 = 2;
    wp::float32 var_11;
    wp::vec_t<3, wp::float32> var_12;
    const wp::int32 var_13 = 3;
    wp::float32 var_14;
    const wp::int32 var_15 = 4;
    wp::float32 var_16;
    const wp::int32 var_17 = 5;
    wp::float32 var_18;
    const wp::int32 var_19 = 0;
    wp::float32 var_20;
    const wp::int32 var_21 = 1;
    wp::float32 var_22;
    const wp::int32 var_23 = 2;
    wp::float32 var_24;
    wp::vec_t<6, wp::float32> var_25;
    wp::int32* var_26;
    wp::int32 var_27;
    const wp::int32 var_28 = 1;
    wp::int32 var_29;
    wp::int32* var_30;
    const wp::int32 var_31 = 1;
    wp::int32 var_32;
    wp::vec_t<3, wp::float32>* var_33;
    wp::vec_t<3, wp::float32> var_34;
    const wp::int32 var_35 = 2;
    wp::vec_t<3, wp::float32> var_36;
    const wp::float32 var_37 = 0.0;
    wp::float32 var_38;
    wp::int32* var_39;
    wp::int32 var_40;
    const wp::int32 var_41 = 1;
    wp::int32 var_42;
    wp::range_t var_43;
    wp::int32 var_44;
    wp::vec_t<6, wp::float32>* var_45;
    wp::vec_t<6, wp::float32> var_46;
    const wp::int32 var_47 = 2;
    wp::vec_t<6, wp::float32> var_48;
    wp::vec_t<6, wp::float32> var_49;
    bool var_50;
    wp::vec_t<3, wp::float32>* var_51;
    wp::vec_t<3, wp::float32> var_52;
    const wp::int32 var_53 = 2;
    wp::vec_t<3, wp::float32> var_54;
    wp::vec_t<3, wp::float32> var_55;
    wp::float32 var_56;
    wp::vec_t<3, wp::float32> var_57;
    wp::float32 var_58;
    wp::float32 var_59;
    wp::float32 var_60;
    bool var_61;
    wp::float32 var_62;
    //---------
    // forward
    // def _apply_ft(                                                                         <L 965>
    // worldid, dofid = wp.tid()                                                              <L 980>
    builtin_tid2d(var_0, var_1);
    // cdof = cdof_in[worldid, dofid]                                                         <L 981>
    var_2 = wp::address(var_cdof_in, var_0, var_1);
    var_5 = wp::load(var_2, var_cdof_in, var_4);
    var_3 = wp::copy(var_5);
    // rotational_cdof = wp.vec3(cdof[0], cdof[1], cdof[2])                                   <L 982>
    var_7 = wp::extract(var_3, var_6);
    var_9 = wp::extract(var_3, var_8);
    var_11 = wp::extract(var_3, var_10);
    var_12 = wp::vec_t<3, wp::float32>(var_7, var_9, var_11);
    // jac = wp.spatial_vector(cdof[3], cdof[4], cdof[5], cdof[0], cdof[1], cdof[2])          <L 983>
    var_14 = wp::extract(var_3, var_13);
    var_16 = wp::extract(var_3, var_15);
    var_18 = wp::extract(var_3, var_17);
    var_20 = wp::extract(var_3, var_19);
    var_22 = wp::extract(var_3, var_21);
    var_24 = wp::extract(var_3, var_23);
    var_25 = wp::vec_t<6, wp::float32>({var_14, var_16, var_18, var_20, var_22, var_24});
    // dofbodyid = dof_bodyid[dofid]                                                          <L 985>
    var_26 = wp::address(var_dof_bodyid, var_1);
    var_29 = wp::load(var_26, var_dof_bodyid, var_28);
    var_27 = wp::copy(var_29);
    // subtree_com = subtree_com_in[worldid, body_rootid[dofbodyid]]                          <L 986>
    var_30 = wp::address(var_body_rootid, var_27);
    var_32 = wp::load(var_30, var_body_rootid, var_31);
    var_33 = wp::address(var_subtree_com_in, var_0, var_32);
    var_36 = wp::load(var_33, var_subtree_com_in, var_35);
    var_34 = wp::copy(var_36);
    // accumul = float(0.0)                                                                   <L 987>
    var_38 = wp::float(var_37);
    // for bodyid in range(dofbodyid, dofbodyid + body_subtreenum[dofbodyid]):                <L 990>
    var_39 = wp::address(var_body_subtreenum, var_27);
    var_42 = wp::load(var_39, var_body_subtreenum, var_41);
    var_40 = wp::add(var_27, var_42);
    var_43 = wp::range(var_27, var_40);
    start_for_0:;
        if (iter_cmp(var_43) == 0) goto end_for_0;
        var_44 = wp::iter_next(var_43);
        // ft_body = ft_in[worldid, bodyid]                                                   <L 991>
        var_45 = wp::address(var_ft_in, var_0, var_44);
        var_48 = wp::load(var_45, var_ft_in, var_47);
        var_46 = wp::copy(var_48);
        // if ft_body == wp.spatial_vector():                                                 <L 992>
        var_49 = wp::vec_t<6, wp::float32>();
        var_50 = (var_46 == var_49);
        if (var_50) {
            // continue                                                                       <L 993>
            goto start_for_0;
        }
        // offset = xipos_in[worldid, bodyid] - subtree_com                                   <L 994>
        var_51 = wp::address(var_xipos_in, var_0, var_44);
        var_54 = wp::load(var_51, var_xipos_in, var_53);
        var_52 = wp::sub(var_54, var_34);
        // cross_term = wp.cross(rotational_cdof, offset)                                     <L 995>
        var_55 = wp::cross(var_12, var_52);
        // accumul += wp.dot(jac, ft_body) + wp.dot(cross_term, wp.spatial_top(ft_body))       <L 996>
        var_56 = wp::dot(var_25, var_46);
        var_57 = wp::spatial_top(var_46);
        var_58 = wp::dot(var_55, var_57);
        var_59 = wp::add(var_56, var_58);
        var_60 = wp::add(var_38, var_59);
        wp::assign(var_38, var_60);
        goto start_for_0;
    end_for_0:;
    // if flg_add:                                                                            <L 998>
    var_61 = wp::copy(var_flg_add);
    if (var_61) {
        // qfrc_out[worldid, dofid] += accumul                                                <L 999>
        var_62 = wp::atomic_add(var_qfrc_out, var_0, var_1, var_38);
    }
    else {
        // qfrc_out[worldid, dofid] = accumul                                                 <L 1001>
        wp::array_store(var_qfrc_out, var_0, var_1, var_38);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _apply_ft_9dc677d0_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__apply_ft_9dc677d0 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _apply_ft_9dc677d0_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _apply_ft_9dc677d0_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _apply_ft_9dc677d0_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__apply_ft_9dc677d0 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _apply_ft_9dc677d0_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _apply_ft_9dc677d0_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__apply_ft_9dc677d0 *_wp_args)
{
    _apply_ft_9dc677d0_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

