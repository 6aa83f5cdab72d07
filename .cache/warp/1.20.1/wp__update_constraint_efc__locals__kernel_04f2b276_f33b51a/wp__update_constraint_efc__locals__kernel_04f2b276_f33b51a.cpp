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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:498
static wp::vec_t<2, wp::float32> _eval_elliptic_middle_0(
    wp::float32 var_N,
    wp::float32 var_T,
    wp::float32 var_D0,
    wp::float32 var_mu,
    wp::float32 var_ufrictionj,
    bool var_is_normal)
{
    //---------
    // primal vars
    wp::float32 var_0;
    const wp::float32 var_1 = 1.0;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    bool var_11;
    const wp::float32 var_12 = 0.5;
    wp::float32 var_13;
    wp::float32 var_14;
    wp::float32 var_15;
    wp::vec_t<2, wp::float32> var_16;
    wp::float32 var_17;
    wp::float32 var_18;
    wp::float32 var_19;
    const wp::float32 var_20 = 0.0;
    wp::vec_t<2, wp::float32> var_21;
    //---------
    // forward
    // def _eval_elliptic_middle(                                                             <L 499>
    // dm = math.safe_div(D0, mu * mu * (1.0 + mu * mu))                                      <L 509>
    var_0 = wp::mul(var_mu, var_mu);
    var_2 = wp::mul(var_mu, var_mu);
    var_3 = wp::add(var_1, var_2);
    var_4 = wp::mul(var_0, var_3);
    var_5 = safe_div_0(var_D0, var_4);
    // nmt = N - mu * T                                                                       <L 510>
    var_6 = wp::mul(var_mu, var_T);
    var_7 = wp::sub(var_N, var_6);
    // force_normal = -dm * nmt * mu                                                          <L 511>
    var_8 = wp::neg(var_5);
    var_9 = wp::mul(var_8, var_7);
    var_10 = wp::mul(var_9, var_mu);
    // if is_normal:                                                                          <L 512>
    var_11 = wp::copy(var_is_normal);
    if (var_11) {
        // return wp.vec2(force_normal, 0.5 * dm * nmt * nmt)                                 <L 513>
        var_13 = wp::mul(var_12, var_5);
        var_14 = wp::mul(var_13, var_7);
        var_15 = wp::mul(var_14, var_7);
        var_16 = wp::vec_t<2, wp::float32>(var_10, var_15);
        return var_16;
    }
    // return wp.vec2(-math.safe_div(force_normal, T) * ufrictionj, 0.0)                      <L 514>
    var_17 = safe_div_0(var_10, var_T);
    var_18 = wp::neg(var_17);
    var_19 = wp::mul(var_18, var_ufrictionj);
    var_21 = wp::vec_t<2, wp::float32>(var_19, var_20);
    return var_21;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:517
static wp::vec_t<3, wp::float32> _eval_constraint_0(
    bool var_is_equality,
    bool var_is_friction,
    bool var_is_elliptic,
    wp::float32 var_jaref,
    wp::float32 var_D,
    wp::float32 var_frictionloss,
    wp::int32 var_efcid,
    wp::int32 var_efcid0,
    wp::float32 var_jaref0,
    wp::float32 var_D0,
    wp::float32 var_mu,
    wp::float32 var_ufrictionj,
    wp::float32 var_TT)
{
    //---------
    // primal vars
    bool var_0;
    wp::float32 var_1;
    wp::float32 var_2;
    const wp::float32 var_3 = 0.5;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    const wp::int32 var_7 = 1;
    const wp::int32 var_8 = 1;
    wp::float32 var_9;
    wp::vec_t<3, wp::float32> var_10;
    bool var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    bool var_14;
    const wp::int32 var_15 = 2;
    const wp::int32 var_16 = 2;
    wp::float32 var_17;
    wp::float32 var_18;
    const wp::float32 var_19 = 0.5;
    wp::float32 var_20;
    wp::float32 var_21;
    wp::float32 var_22;
    wp::vec_t<3, wp::float32> var_23;
    bool var_24;
    wp::float32 var_25;
    const wp::int32 var_26 = 3;
    const wp::int32 var_27 = 3;
    wp::float32 var_28;
    wp::float32 var_29;
    const wp::float32 var_30 = 0.5;
    wp::float32 var_31;
    wp::float32 var_32;
    wp::float32 var_33;
    wp::vec_t<3, wp::float32> var_34;
    wp::float32 var_35;
    wp::float32 var_36;
    const wp::int32 var_37 = 1;
    const wp::int32 var_38 = 1;
    wp::float32 var_39;
    const wp::float32 var_40 = 0.5;
    wp::float32 var_41;
    wp::float32 var_42;
    wp::float32 var_43;
    wp::vec_t<3, wp::float32> var_44;
    bool var_45;
    wp::float32 var_46;
    const wp::float32 var_47 = 0.0;
    bool var_48;
    const wp::float32 var_49 = 0.0;
    wp::float32 var_50;
    wp::float32 var_51;
    bool var_52;
    wp::float32 var_53;
    bool var_54;
    bool var_55;
    const wp::float32 var_56 = 0.0;
    bool var_57;
    const wp::float32 var_58 = 0.0;
    bool var_59;
    const wp::float32 var_60 = 0.0;
    const wp::int32 var_61 = 0;
    const wp::int32 var_62 = 0;
    wp::float32 var_63;
    const wp::float32 var_64 = 0.0;
    wp::vec_t<3, wp::float32> var_65;
    bool var_66;
    wp::float32 var_67;
    wp::float32 var_68;
    const wp::float32 var_69 = 0.0;
    bool var_70;
    bool var_71;
    const wp::float32 var_72 = 0.0;
    bool var_73;
    const wp::float32 var_74 = 0.0;
    bool var_75;
    wp::float32 var_76;
    wp::float32 var_77;
    const wp::int32 var_78 = 1;
    const wp::int32 var_79 = 1;
    wp::float32 var_80;
    const wp::float32 var_81 = 0.5;
    wp::float32 var_82;
    wp::float32 var_83;
    wp::float32 var_84;
    wp::vec_t<3, wp::float32> var_85;
    bool var_86;
    wp::vec_t<2, wp::float32> var_87;
    const wp::int32 var_88 = 0;
    wp::float32 var_89;
    const wp::int32 var_90 = 4;
    const wp::int32 var_91 = 4;
    wp::float32 var_92;
    const wp::int32 var_93 = 1;
    wp::float32 var_94;
    wp::vec_t<3, wp::float32> var_95;
    const wp::float32 var_96 = 0.0;
    bool var_97;
    const wp::float32 var_98 = 0.0;
    const wp::int32 var_99 = 0;
    const wp::int32 var_100 = 0;
    wp::float32 var_101;
    const wp::float32 var_102 = 0.0;
    wp::vec_t<3, wp::float32> var_103;
    wp::float32 var_104;
    wp::float32 var_105;
    const wp::int32 var_106 = 1;
    const wp::int32 var_107 = 1;
    wp::float32 var_108;
    const wp::float32 var_109 = 0.5;
    wp::float32 var_110;
    wp::float32 var_111;
    wp::float32 var_112;
    wp::vec_t<3, wp::float32> var_113;
    //---------
    // forward
    // def _eval_constraint(                                                                  <L 518>
    // if is_equality:                                                                        <L 534>
    var_0 = wp::copy(var_is_equality);
    if (var_0) {
        // force = -D * jaref                                                                 <L 535>
        var_1 = wp::neg(var_D);
        var_2 = wp::mul(var_1, var_jaref);
        // cost = 0.5 * D * jaref * jaref                                                     <L 536>
        var_4 = wp::mul(var_3, var_D);
        var_5 = wp::mul(var_4, var_jaref);
        var_6 = wp::mul(var_5, var_jaref);
        // return wp.vec3(force, float(types.ConstraintState.QUADRATIC.value), cost)          <L 537>
        var_9 = wp::float(var_8);
        var_10 = wp::vec_t<3, wp::float32>(var_2, var_9, var_6);
        return var_10;
    }
    // if is_friction:                                                                        <L 539>
    var_11 = wp::copy(var_is_friction);
    if (var_11) {
        // rf = math.safe_div(frictionloss, D)                                                <L 540>
        var_12 = safe_div_0(var_frictionloss, var_D);
        // if jaref <= -rf:                                                                   <L 541>
        var_13 = wp::neg(var_12);
        var_14 = (var_jaref <= var_13);
        if (var_14) {
            // return wp.vec3(frictionloss, float(types.ConstraintState.LINEARNEG.value), -frictionloss * (0.5 * rf + jaref))       <L 542>
            var_17 = wp::float(var_16);
            var_18 = wp::neg(var_frictionloss);
            var_20 = wp::mul(var_19, var_12);
            var_21 = wp::add(var_20, var_jaref);
            var_22 = wp::mul(var_18, var_21);
            var_23 = wp::vec_t<3, wp::float32>(var_frictionloss, var_17, var_22);
            return var_23;
        }
        else {
            // elif jaref >= rf:                                                              <L 543>
            var_24 = (var_jaref >= var_12);
            if (var_24) {
                // return wp.vec3(-frictionloss, float(types.ConstraintState.LINEARPOS.value), -frictionloss * (0.5 * rf - jaref))       <L 544>
                var_25 = wp::neg(var_frictionloss);
                var_28 = wp::float(var_27);
                var_29 = wp::neg(var_frictionloss);
                var_31 = wp::mul(var_30, var_12);
                var_32 = wp::sub(var_31, var_jaref);
                var_33 = wp::mul(var_29, var_32);
                var_34 = wp::vec_t<3, wp::float32>(var_25, var_28, var_33);
                return var_34;
            }
            else {
                // return wp.vec3(-D * jaref, float(types.ConstraintState.QUADRATIC.value), 0.5 * D * jaref * jaref)       <L 546>
                var_35 = wp::neg(var_D);
                var_36 = wp::mul(var_35, var_jaref);
                var_39 = wp::float(var_38);
                var_41 = wp::mul(var_40, var_D);
                var_42 = wp::mul(var_41, var_jaref);
                var_43 = wp::mul(var_42, var_jaref);
                var_44 = wp::vec_t<3, wp::float32>(var_36, var_39, var_43);
                return var_44;
            }
        }
    }
    // if is_elliptic:                                                                        <L 548>
    var_45 = wp::copy(var_is_elliptic);
    if (var_45) {
        // N = jaref0 * mu                                                                    <L 549>
        var_46 = wp::mul(var_jaref0, var_mu);
        // if TT <= 0.0:                                                                      <L 550>
        var_48 = (var_TT <= var_47);
        if (var_48) {
            // T = 0.0                                                                        <L 551>
        }
        else {
            // T = wp.sqrt(TT)                                                                <L 553>
            var_50 = wp::sqrt(var_TT);
        }
        var_51 = wp::where(var_48, var_49, var_50);
        // if (N >= mu * T) or ((T <= 0.0) and (N >= 0.0)):                                   <L 556>
        var_53 = wp::mul(var_mu, var_51);
        var_54 = (var_46 >= var_53);
        var_52 = var_54;
        if (!var_52) {
            var_57 = (var_51 <= var_56);
            var_55 = var_57;
            if (var_55) {
                var_59 = (var_46 >= var_58);
                var_55 = var_55 && var_59;
            }
            var_52 = var_52 || var_55;
        }
        if (var_52) {
            // return wp.vec3(0.0, float(types.ConstraintState.SATISFIED.value), 0.0)         <L 557>
            var_63 = wp::float(var_62);
            var_65 = wp::vec_t<3, wp::float32>(var_60, var_63, var_64);
            return var_65;
        }
        else {
            // elif (mu * N + T <= 0.0) or ((T <= 0.0) and (N < 0.0)):                        <L 559>
            var_67 = wp::mul(var_mu, var_46);
            var_68 = wp::add(var_67, var_51);
            var_70 = (var_68 <= var_69);
            var_66 = var_70;
            if (!var_66) {
                var_73 = (var_51 <= var_72);
                var_71 = var_73;
                if (var_71) {
                    var_75 = (var_46 < var_74);
                    var_71 = var_71 && var_75;
                }
                var_66 = var_66 || var_71;
            }
            if (var_66) {
                // return wp.vec3(-D * jaref, float(types.ConstraintState.QUADRATIC.value), 0.5 * D * jaref * jaref)       <L 560>
                var_76 = wp::neg(var_D);
                var_77 = wp::mul(var_76, var_jaref);
                var_80 = wp::float(var_79);
                var_82 = wp::mul(var_81, var_D);
                var_83 = wp::mul(var_82, var_jaref);
                var_84 = wp::mul(var_83, var_jaref);
                var_85 = wp::vec_t<3, wp::float32>(var_77, var_80, var_84);
                return var_85;
            }
            else {
                // is_normal = efcid == efcid0                                                <L 563>
                var_86 = (var_efcid == var_efcid0);
                // fc = _eval_elliptic_middle(N, T, D0, mu, ufrictionj, is_normal)            <L 564>
                var_87 = _eval_elliptic_middle_0(var_46, var_51, var_D0, var_mu, var_ufrictionj, var_86);
                // return wp.vec3(fc[0], float(types.ConstraintState.CONE.value), fc[1])       <L 565>
                var_89 = wp::extract(var_87, var_88);
                var_92 = wp::float(var_91);
                var_94 = wp::extract(var_87, var_93);
                var_95 = wp::vec_t<3, wp::float32>(var_89, var_92, var_94);
                return var_95;
            }
        }
    }
    // if jaref >= 0.0:                                                                       <L 567>
    var_97 = (var_jaref >= var_96);
    if (var_97) {
        // return wp.vec3(0.0, float(types.ConstraintState.SATISFIED.value), 0.0)             <L 568>
        var_101 = wp::float(var_100);
        var_103 = wp::vec_t<3, wp::float32>(var_98, var_101, var_102);
        return var_103;
    }
    else {
        // return wp.vec3(-D * jaref, float(types.ConstraintState.QUADRATIC.value), 0.5 * D * jaref * jaref)       <L 570>
        var_104 = wp::neg(var_D);
        var_105 = wp::mul(var_104, var_jaref);
        var_108 = wp::float(var_107);
        var_110 = wp::mul(var_109, var_D);
        var_111 = wp::mul(var_110, var_jaref);
        var_112 = wp::mul(var_111, var_jaref);
        var_113 = wp::vec_t<3, wp::float32>(var_105, var_108, var_112);
        return var_113;
    }
    return {};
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:498
static void adj__eval_elliptic_middle_0(
    wp::float32 var_N,
    wp::float32 var_T,
    wp::float32 var_D0,
    wp::float32 var_mu,
    wp::float32 var_ufrictionj,
    bool var_is_normal,
    wp::float32 & adj_N,
    wp::float32 & adj_T,
    wp::float32 & adj_D0,
    wp::float32 & adj_mu,
    wp::float32 & adj_ufrictionj,
    bool & adj_is_normal,
    wp::vec_t<2, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:517
static void adj__eval_constraint_0(
    bool var_is_equality,
    bool var_is_friction,
    bool var_is_elliptic,
    wp::float32 var_jaref,
    wp::float32 var_D,
    wp::float32 var_frictionloss,
    wp::int32 var_efcid,
    wp::int32 var_efcid0,
    wp::float32 var_jaref0,
    wp::float32 var_D0,
    wp::float32 var_mu,
    wp::float32 var_ufrictionj,
    wp::float32 var_TT,
    bool & adj_is_equality,
    bool & adj_is_friction,
    bool & adj_is_elliptic,
    wp::float32 & adj_jaref,
    wp::float32 & adj_D,
    wp::float32 & adj_frictionloss,
    wp::int32 & adj_efcid,
    wp::int32 & adj_efcid0,
    wp::float32 & adj_jaref0,
    wp::float32 & adj_D0,
    wp::float32 & adj_mu,
    wp::float32 & adj_ufrictionj,
    wp::float32 & adj_TT,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args__update_constraint_efc__locals__kernel_488b3e9a {
    wp::array_t<wp::float32> opt_impratio_invsqrt;
    wp::array_t<wp::int32> ne_in;
    wp::array_t<wp::int32> nf_in;
    wp::array_t<wp::int32> nefc_in;
    wp::array_t<wp::vec_t<5, wp::float32>> contact_friction_in;
    wp::array_t<wp::int32> contact_dim_in;
    wp::array_t<wp::int32> contact_efc_address_in;
    wp::array_t<wp::int32> efc_type_in;
    wp::array_t<wp::int32> efc_id_in;
    wp::array_t<wp::float32> efc_D_in;
    wp::array_t<wp::float32> efc_frictionloss_in;
    wp::array_t<wp::int32> nacon_in;
    wp::array_t<wp::float32> ctx_Jaref_in;
    wp::array_t<bool> ctx_ls_exhausted_in;
    wp::array_t<bool> ctx_done_in;
    wp::array_t<wp::float32> efc_force_out;
    wp::array_t<wp::int32> efc_state_out;
    wp::array_t<wp::int32> quad_changed_ids_out;
    wp::array_t<wp::int32> quad_changed_count_out;
    wp::array_t<wp::int32> state_changed_count_out;
};


template <bool wp_linear_contiguous>
static void _update_constraint_efc__locals__kernel_488b3e9a_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__update_constraint_efc__locals__kernel_488b3e9a *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::float32> var_opt_impratio_invsqrt = _wp_args->opt_impratio_invsqrt;
    wp::array_t<wp::int32> var_ne_in = _wp_args->ne_in;
    wp::array_t<wp::int32> var_nf_in = _wp_args->nf_in;
    wp::array_t<wp::int32> var_nefc_in = _wp_args->nefc_in;
    wp::array_t<wp::vec_t<5, wp::float32>> var_contact_friction_in = _wp_args->contact_friction_in;
    wp::array_t<wp::int32> var_contact_dim_in = _wp_args->contact_dim_in;
    wp::array_t<wp::int32> var_contact_efc_address_in = _wp_args->contact_efc_address_in;
    wp::array_t<wp::int32> var_efc_type_in = _wp_args->efc_type_in;
    wp::array_t<wp::int32> var_efc_id_in = _wp_args->efc_id_in;
    wp::array_t<wp::float32> var_efc_D_in = _wp_args->efc_D_in;
    wp::array_t<wp::float32> var_efc_frictionloss_in = _wp_args->efc_frictionloss_in;
    wp::array_t<wp::int32> var_nacon_in = _wp_args->nacon_in;
    wp::array_t<wp::float32> var_ctx_Jaref_in = _wp_args->ctx_Jaref_in;
    wp::array_t<bool> var_ctx_ls_exhausted_in = _wp_args->ctx_ls_exhausted_in;
    wp::array_t<bool> var_ctx_done_in = _wp_args->ctx_done_in;
    wp::array_t<wp::float32> var_efc_force_out = _wp_args->efc_force_out;
    wp::array_t<wp::int32> var_efc_state_out = _wp_args->efc_state_out;
    wp::array_t<wp::int32> var_quad_changed_ids_out = _wp_args->quad_changed_ids_out;
    wp::array_t<wp::int32> var_quad_changed_count_out = _wp_args->quad_changed_count_out;
    wp::array_t<wp::int32> var_state_changed_count_out = _wp_args->state_changed_count_out;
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
    bool var_8;
    const wp::int32 var_9 = 0;
    bool var_10;
    bool* var_11;
    const wp::int32 var_12 = 1;
    bool var_13;
    const wp::int32 var_14 = 1;
    wp::int32 var_15;
    wp::int32* var_16;
    bool var_17;
    const wp::int32 var_18 = 1;
    wp::int32 var_19;
    const bool var_20 = true;
    wp::int32* var_21;
    wp::int32 var_22;
    const wp::int32 var_23 = 2;
    wp::int32 var_24;
    wp::float32* var_25;
    wp::float32 var_26;
    const wp::int32 var_27 = 2;
    wp::float32 var_28;
    wp::float32* var_29;
    wp::float32 var_30;
    const wp::int32 var_31 = 2;
    wp::float32 var_32;
    wp::int32* var_33;
    wp::int32 var_34;
    const wp::int32 var_35 = 1;
    wp::int32 var_36;
    wp::int32* var_37;
    wp::int32 var_38;
    const wp::int32 var_39 = 1;
    wp::int32 var_40;
    bool var_41;
    bool var_42;
    bool var_43;
    wp::int32 var_44;
    bool var_45;
    wp::int32* var_46;
    const wp::int32 var_47 = 7;
    bool var_48;
    const wp::int32 var_49 = 2;
    wp::int32 var_50;
    wp::float32* var_51;
    wp::float32 var_52;
    const wp::int32 var_53 = 2;
    wp::float32 var_54;
    const wp::float32 var_55 = 0.0;
    wp::float32 var_56;
    const wp::int32 var_57 = -1;
    const wp::float32 var_58 = 0.0;
    wp::float32 var_59;
    const wp::float32 var_60 = 0.0;
    wp::float32 var_61;
    const wp::float32 var_62 = 0.0;
    wp::float32 var_63;
    const wp::float32 var_64 = 0.0;
    wp::float32 var_65;
    const wp::float32 var_66 = 0.0;
    wp::float32 var_67;
    bool var_68;
    wp::int32* var_69;
    wp::int32 var_70;
    const wp::int32 var_71 = 2;
    wp::int32 var_72;
    const wp::int32 var_73 = 0;
    wp::int32* var_74;
    bool var_75;
    const wp::int32 var_76 = 1;
    wp::int32 var_77;
    const wp::int32 var_78 = 0;
    wp::int32* var_79;
    wp::int32 var_80;
    const wp::int32 var_81 = 2;
    wp::int32 var_82;
    const wp::int32 var_83 = 0;
    bool var_84;
    wp::int32* var_85;
    wp::int32 var_86;
    const wp::int32 var_87 = 1;
    wp::int32 var_88;
    wp::vec_t<5, wp::float32>* var_89;
    wp::vec_t<5, wp::float32> var_90;
    const wp::int32 var_91 = 1;
    wp::vec_t<5, wp::float32> var_92;
    const wp::int32 var_93 = 0;
    wp::float32 var_94;
    wp::shape_t* var_95;
    const wp::int32 var_96 = 0;
    wp::int32 var_97;
    wp::shape_t var_98;
    wp::int32 var_99;
    wp::float32* var_100;
    wp::float32 var_101;
    const wp::int32 var_102 = 1;
    wp::float32 var_103;
    wp::float32* var_104;
    wp::float32 var_105;
    const wp::int32 var_106 = 2;
    wp::float32 var_107;
    wp::float32* var_108;
    wp::float32 var_109;
    const wp::int32 var_110 = 2;
    wp::float32 var_111;
    const wp::int32 var_112 = 1;
    wp::range_t var_113;
    wp::int32 var_114;
    wp::int32* var_115;
    wp::int32 var_116;
    const wp::int32 var_117 = 2;
    wp::int32 var_118;
    const wp::int32 var_119 = 0;
    bool var_120;
    const wp::int32 var_121 = 1;
    wp::int32 var_122;
    wp::float32 var_123;
    wp::float32* var_124;
    wp::float32 var_125;
    const wp::int32 var_126 = 2;
    wp::float32 var_127;
    wp::float32 var_128;
    wp::float32 var_129;
    bool var_130;
    wp::float32 var_131;
    wp::float32 var_132;
    wp::int32 var_133;
    wp::float32 var_134;
    wp::float32 var_135;
    wp::float32 var_136;
    wp::vec_t<3, wp::float32> var_137;
    const wp::int32 var_138 = 1;
    wp::float32 var_139;
    wp::int32 var_140;
    const wp::int32 var_141 = 0;
    wp::float32 var_142;
    const bool var_143 = true;
    const wp::int32 var_144 = 1;
    bool var_145;
    const wp::int32 var_146 = 1;
    bool var_147;
    bool var_148;
    const wp::int32 var_149 = 1;
    wp::int32 var_150;
    bool var_151;
    const wp::int32 var_152 = 1;
    wp::int32 var_153;
    //---------
    // forward
    // def kernel(                                                                            <L 1894>
    // worldid, efcid = wp.tid()                                                              <L 1921>
    builtin_tid2d(var_0, var_1);
    // if ctx_done_in[worldid]:                                                               <L 1923>
    var_2 = wp::address(var_ctx_done_in, var_0);
    var_4 = wp::load(var_2, var_ctx_done_in, var_3);
    if (var_4) {
        // return                                                                             <L 1924>
        return;
    }
    var_6 = wp::load(var_2, var_ctx_done_in, var_5);
    // if wp.static(TRACK_CHANGES):                                                           <L 1928>
    // if efcid == 0 and ctx_ls_exhausted_in[worldid]:                                        <L 1929>
    var_10 = (var_1 == var_9);
    var_8 = var_10;
    if (var_8) {
        var_11 = wp::address(var_ctx_ls_exhausted_in, var_0);
        var_13 = wp::load(var_11, var_ctx_ls_exhausted_in, var_12);
        var_8 = var_8 && var_13;
    }
    if (var_8) {
        // wp.atomic_add(state_changed_count_out, worldid, 1)                                 <L 1930>
        var_15 = wp::atomic_add(var_state_changed_count_out, var_0, var_14);
    }
    // if efcid >= nefc_in[worldid]:                                                          <L 1932>
    var_16 = wp::address(var_nefc_in, var_0);
    var_19 = wp::load(var_16, var_nefc_in, var_18);
    var_17 = (var_1 >= var_19);
    if (var_17) {
        // return                                                                             <L 1933>
        return;
    }
    // if wp.static(TRACK_CHANGES):                                                           <L 1936>
    // old_state = efc_state_out[worldid, efcid]                                              <L 1937>
    var_21 = wp::address(var_efc_state_out, var_0, var_1);
    var_24 = wp::load(var_21, var_efc_state_out, var_23);
    var_22 = wp::copy(var_24);
    // efc_D = efc_D_in[worldid, efcid]                                                       <L 1939>
    var_25 = wp::address(var_efc_D_in, var_0, var_1);
    var_28 = wp::load(var_25, var_efc_D_in, var_27);
    var_26 = wp::copy(var_28);
    // Jaref = ctx_Jaref_in[worldid, efcid]                                                   <L 1940>
    var_29 = wp::address(var_ctx_Jaref_in, var_0, var_1);
    var_32 = wp::load(var_29, var_ctx_Jaref_in, var_31);
    var_30 = wp::copy(var_32);
    // ne = ne_in[worldid]                                                                    <L 1942>
    var_33 = wp::address(var_ne_in, var_0);
    var_36 = wp::load(var_33, var_ne_in, var_35);
    var_34 = wp::copy(var_36);
    // nf = nf_in[worldid]                                                                    <L 1943>
    var_37 = wp::address(var_nf_in, var_0);
    var_40 = wp::load(var_37, var_nf_in, var_39);
    var_38 = wp::copy(var_40);
    // is_equality = efcid < ne                                                               <L 1945>
    var_41 = (var_1 < var_34);
    // is_friction = (not is_equality) and (efcid < ne + nf)                                  <L 1946>
    var_43 = wp::unot(var_41);
    var_42 = var_43;
    if (var_42) {
        var_44 = wp::add(var_34, var_38);
        var_45 = (var_1 < var_44);
        var_42 = var_42 && var_45;
    }
    // is_elliptic = efc_type_in[worldid, efcid] == types.ConstraintType.CONTACT_ELLIPTIC       <L 1947>
    var_46 = wp::address(var_efc_type_in, var_0, var_1);
    var_50 = wp::load(var_46, var_efc_type_in, var_49);
    var_48 = (var_50 == var_47);
    // frictionloss = efc_frictionloss_in[worldid, efcid] if is_friction else 0.0             <L 1949>
    if (var_42) {
        var_51 = wp::address(var_efc_frictionloss_in, var_0, var_1);
        var_54 = wp::load(var_51, var_efc_frictionloss_in, var_53);
        var_52 = wp::copy(var_54);
    }
    else {
    }
    var_56 = wp::where(var_42, var_52, var_55);
    // efcid0 = -1                                                                            <L 1951>
    // jaref0 = float(0.0)                                                                    <L 1952>
    var_59 = wp::float(var_58);
    // D0 = float(0.0)                                                                        <L 1953>
    var_61 = wp::float(var_60);
    // mu = float(0.0)                                                                        <L 1954>
    var_63 = wp::float(var_62);
    // ufrictionj = float(0.0)                                                                <L 1955>
    var_65 = wp::float(var_64);
    // TT = float(0.0)                                                                        <L 1956>
    var_67 = wp::float(var_66);
    // if is_elliptic:                                                                        <L 1958>
    var_68 = wp::copy(var_48);
    if (var_68) {
        // conid = efc_id_in[worldid, efcid]                                                  <L 1959>
        var_69 = wp::address(var_efc_id_in, var_0, var_1);
        var_72 = wp::load(var_69, var_efc_id_in, var_71);
        var_70 = wp::copy(var_72);
        // if conid >= nacon_in[0]:                                                           <L 1960>
        var_74 = wp::address(var_nacon_in, var_73);
        var_77 = wp::load(var_74, var_nacon_in, var_76);
        var_75 = (var_70 >= var_77);
        if (var_75) {
            // return                                                                         <L 1961>
            return;
        }
        // efcid0 = contact_efc_address_in[conid, 0]                                          <L 1962>
        var_79 = wp::address(var_contact_efc_address_in, var_70, var_78);
        var_82 = wp::load(var_79, var_contact_efc_address_in, var_81);
        var_80 = wp::copy(var_82);
        // if efcid0 < 0:                                                                     <L 1963>
        var_84 = (var_80 < var_83);
        if (var_84) {
            // return                                                                         <L 1964>
            return;
        }
        // dim = contact_dim_in[conid]                                                        <L 1966>
        var_85 = wp::address(var_contact_dim_in, var_70);
        var_88 = wp::load(var_85, var_contact_dim_in, var_87);
        var_86 = wp::copy(var_88);
        // friction = contact_friction_in[conid]                                              <L 1967>
        var_89 = wp::address(var_contact_friction_in, var_70);
        var_92 = wp::load(var_89, var_contact_friction_in, var_91);
        var_90 = wp::copy(var_92);
        // mu = friction[0] * opt_impratio_invsqrt[worldid % opt_impratio_invsqrt.shape[0]]       <L 1968>
        var_94 = wp::extract(var_90, var_93);
        var_95 = &(var_opt_impratio_invsqrt.shape);
        var_98 = wp::load(var_95);
        var_97 = wp::extract(var_98, var_96);
        var_99 = wp::mod(var_0, var_97);
        var_100 = wp::address(var_opt_impratio_invsqrt, var_99);
        var_103 = wp::load(var_100, var_opt_impratio_invsqrt, var_102);
        var_101 = wp::mul(var_94, var_103);
        // jaref0 = ctx_Jaref_in[worldid, efcid0]                                             <L 1969>
        var_104 = wp::address(var_ctx_Jaref_in, var_0, var_80);
        var_107 = wp::load(var_104, var_ctx_Jaref_in, var_106);
        var_105 = wp::copy(var_107);
        // D0 = efc_D_in[worldid, efcid0]                                                     <L 1970>
        var_108 = wp::address(var_efc_D_in, var_0, var_80);
        var_111 = wp::load(var_108, var_efc_D_in, var_110);
        var_109 = wp::copy(var_111);
        // for j in range(1, dim):                                                            <L 1972>
        var_113 = wp::range(var_112, var_86);
        start_for_4:;
            if (iter_cmp(var_113) == 0) goto end_for_4;
            var_114 = wp::iter_next(var_113);
            // efcidj = contact_efc_address_in[conid, j]                                      <L 1973>
            var_115 = wp::address(var_contact_efc_address_in, var_70, var_114);
            var_118 = wp::load(var_115, var_contact_efc_address_in, var_117);
            var_116 = wp::copy(var_118);
            // if efcidj < 0:                                                                 <L 1974>
            var_120 = (var_116 < var_119);
            if (var_120) {
                // return                                                                     <L 1975>
                return;
            }
            // frictionj = friction[j - 1]                                                    <L 1976>
            var_122 = wp::sub(var_114, var_121);
            var_123 = wp::extract(var_90, var_122);
            // uj = ctx_Jaref_in[worldid, efcidj] * frictionj                                 <L 1977>
            var_124 = wp::address(var_ctx_Jaref_in, var_0, var_116);
            var_127 = wp::load(var_124, var_ctx_Jaref_in, var_126);
            var_125 = wp::mul(var_127, var_123);
            // TT += uj * uj                                                                  <L 1978>
            var_128 = wp::mul(var_125, var_125);
            var_129 = wp::add(var_67, var_128);
            // if efcid == efcidj:                                                            <L 1979>
            var_130 = (var_1 == var_116);
            if (var_130) {
                // ufrictionj = uj * frictionj                                                <L 1980>
                var_131 = wp::mul(var_125, var_123);
            }
            var_132 = wp::where(var_130, var_131, var_65);
            wp::assign(var_65, var_132);
            wp::assign(var_67, var_129);
            goto start_for_4;
        end_for_4:;
    }
    var_133 = wp::where(var_68, var_80, var_57);
    var_134 = wp::where(var_68, var_105, var_59);
    var_135 = wp::where(var_68, var_109, var_61);
    var_136 = wp::where(var_68, var_101, var_63);
    // res = _eval_constraint(                                                                <L 1982>
    // is_equality,                                                                           <L 1983>
    // is_friction,                                                                           <L 1984>
    // is_elliptic,                                                                           <L 1985>
    // Jaref,                                                                                 <L 1986>
    // efc_D,                                                                                 <L 1987>
    // frictionloss,                                                                          <L 1988>
    // efcid,                                                                                 <L 1989>
    // efcid0,                                                                                <L 1990>
    // jaref0,                                                                                <L 1991>
    // D0,                                                                                    <L 1992>
    // mu,                                                                                    <L 1993>
    // ufrictionj,                                                                            <L 1994>
    // TT,                                                                                    <L 1995>
    var_137 = _eval_constraint_0(var_41, var_42, var_48, var_30, var_26, var_56, var_1, var_133, var_134, var_135, var_136, var_65, var_67);
    // new_state = int(res[1])                                                                <L 1998>
    var_139 = wp::extract(var_137, var_138);
    var_140 = wp::int(var_139);
    // efc_force_out[worldid, efcid] = res[0]                                                 <L 1999>
    var_142 = wp::extract(var_137, var_141);
    wp::array_store(var_efc_force_out, var_0, var_1, var_142);
    // efc_state_out[worldid, efcid] = new_state                                              <L 2000>
    wp::array_store(var_efc_state_out, var_0, var_1, var_140);
    // if wp.static(TRACK_CHANGES):                                                           <L 2002>
    // old_quad = old_state == types.ConstraintState.QUADRATIC.value                          <L 2003>
    var_145 = (var_22 == var_144);
    // new_quad = new_state == types.ConstraintState.QUADRATIC.value                          <L 2004>
    var_147 = (var_140 == var_146);
    // if old_quad != new_quad:                                                               <L 2005>
    var_148 = (var_145 != var_147);
    if (var_148) {
        // idx = wp.atomic_add(quad_changed_count_out, worldid, 1)                            <L 2006>
        var_150 = wp::atomic_add(var_quad_changed_count_out, var_0, var_149);
        // quad_changed_ids_out[worldid, idx] = efcid                                         <L 2007>
        wp::array_store(var_quad_changed_ids_out, var_0, var_150, var_1);
    }
    // if old_state != new_state:                                                             <L 2010>
    var_151 = (var_22 != var_140);
    if (var_151) {
        // wp.atomic_add(state_changed_count_out, worldid, 1)                                 <L 2011>
        var_153 = wp::atomic_add(var_state_changed_count_out, var_0, var_152);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _update_constraint_efc__locals__kernel_488b3e9a_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_constraint_efc__locals__kernel_488b3e9a *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _update_constraint_efc__locals__kernel_488b3e9a_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _update_constraint_efc__locals__kernel_488b3e9a_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _update_constraint_efc__locals__kernel_488b3e9a_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_constraint_efc__locals__kernel_488b3e9a *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _update_constraint_efc__locals__kernel_488b3e9a_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _update_constraint_efc__locals__kernel_488b3e9a_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__update_constraint_efc__locals__kernel_488b3e9a *_wp_args)
{
    _update_constraint_efc__locals__kernel_488b3e9a_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

