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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:954
static CUDA_CALLABLE void _linesearch_iterative_kernel__locals___syncthreads_0(
    )
{
WP_TILE_SYNC();}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:212
static wp::vec_t<3, wp::float32> _eval_pt_direct_alpha_zero_0(
    wp::float32 var_jaref,
    wp::float32 var_jv,
    wp::float32 var_d)
{
    //---------
    // primal vars
    wp::float32 var_0;
    const wp::float32 var_1 = 0.5;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    wp::vec_t<3, wp::float32> var_7;
    //---------
    // forward
    // def _eval_pt_direct_alpha_zero(jaref: float, jv: float, d: float) -> wp.vec3:          <L 213>
    // jvD = jv * d                                                                           <L 215>
    var_0 = wp::mul(var_jv, var_d);
    // return wp.vec3(0.5 * d * jaref * jaref, jvD * jaref, jv * jvD)                         <L 216>
    var_2 = wp::mul(var_1, var_d);
    var_3 = wp::mul(var_2, var_jaref);
    var_4 = wp::mul(var_3, var_jaref);
    var_5 = wp::mul(var_0, var_jaref);
    var_6 = wp::mul(var_jv, var_0);
    var_7 = wp::vec_t<3, wp::float32>(var_4, var_5, var_6);
    return var_7;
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:313
static wp::vec_t<3, wp::float32> _eval_frictionloss_pt_0(
    wp::float32 var_x,
    wp::float32 var_f,
    wp::float32 var_rf,
    wp::float32 var_jv,
    wp::float32 var_d)
{
    //---------
    // primal vars
    bool var_0;
    wp::float32 var_1;
    bool var_2;
    bool var_3;
    wp::float32 var_4;
    const wp::float32 var_5 = 0.5;
    wp::float32 var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::vec_t<3, wp::float32> var_11;
    wp::float32 var_12;
    bool var_13;
    const wp::float32 var_14 = -0.5;
    wp::float32 var_15;
    wp::float32 var_16;
    wp::float32 var_17;
    wp::float32 var_18;
    wp::float32 var_19;
    const wp::float32 var_20 = 0.0;
    wp::vec_t<3, wp::float32> var_21;
    const wp::float32 var_22 = -0.5;
    wp::float32 var_23;
    wp::float32 var_24;
    wp::float32 var_25;
    wp::float32 var_26;
    const wp::float32 var_27 = 0.0;
    wp::vec_t<3, wp::float32> var_28;
    //---------
    // forward
    // def _eval_frictionloss_pt(x: float, f: float, rf: float, jv: float, d: float) -> wp.vec3:       <L 314>
    // if (-rf < x) and (x < rf):                                                             <L 316>
    var_1 = wp::neg(var_rf);
    var_2 = (var_1 < var_x);
    var_0 = var_2;
    if (var_0) {
        var_3 = (var_x < var_rf);
        var_0 = var_0 && var_3;
    }
    if (var_0) {
        // jvD = jv * d                                                                       <L 317>
        var_4 = wp::mul(var_jv, var_d);
        // return wp.vec3(0.5 * d * x * x, jvD * x, jv * jvD)                                 <L 318>
        var_6 = wp::mul(var_5, var_d);
        var_7 = wp::mul(var_6, var_x);
        var_8 = wp::mul(var_7, var_x);
        var_9 = wp::mul(var_4, var_x);
        var_10 = wp::mul(var_jv, var_4);
        var_11 = wp::vec_t<3, wp::float32>(var_8, var_9, var_10);
        return var_11;
    }
    else {
        // elif x <= -rf:                                                                     <L 319>
        var_12 = wp::neg(var_rf);
        var_13 = (var_x <= var_12);
        if (var_13) {
            // return wp.vec3(f * (-0.5 * rf - x), -f * jv, 0.0)                              <L 320>
            var_15 = wp::mul(var_14, var_rf);
            var_16 = wp::sub(var_15, var_x);
            var_17 = wp::mul(var_f, var_16);
            var_18 = wp::neg(var_f);
            var_19 = wp::mul(var_18, var_jv);
            var_21 = wp::vec_t<3, wp::float32>(var_17, var_19, var_20);
            return var_21;
        }
        else {
            // return wp.vec3(f * (-0.5 * rf + x), f * jv, 0.0)                               <L 322>
            var_23 = wp::mul(var_22, var_rf);
            var_24 = wp::add(var_23, var_x);
            var_25 = wp::mul(var_f, var_24);
            var_26 = wp::mul(var_f, var_jv);
            var_28 = wp::vec_t<3, wp::float32>(var_25, var_26, var_27);
            return var_28;
        }
    }
    return {};
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:670
static wp::vec_t<3, wp::float32> _compute_efc_eval_pt_alpha_zero_pyramidal_0(
    wp::int32 var_efcid,
    wp::int32 var_ne,
    wp::int32 var_nf,
    wp::float32 var_efc_D,
    wp::array_t<wp::float32> var_efc_frictionloss,
    wp::float32 var_ctx_Jaref,
    wp::float32 var_ctx_jv)
{
    //---------
    // primal vars
    wp::int32 var_0;
    bool var_1;
    const wp::float32 var_2 = 0.0;
    bool var_3;
    wp::vec_t<3, wp::float32> var_4;
    const wp::float32 var_5 = 0.0;
    wp::vec_t<3, wp::float32> var_6;
    bool var_7;
    wp::float32* var_8;
    wp::float32 var_9;
    const wp::int32 var_10 = 1;
    wp::float32 var_11;
    wp::float32 var_12;
    wp::vec_t<3, wp::float32> var_13;
    wp::vec_t<3, wp::float32> var_14;
    //---------
    // forward
    // def _compute_efc_eval_pt_alpha_zero_pyramidal(                                         <L 671>
    // if efcid >= ne + nf:                                                                   <L 683>
    var_0 = wp::add(var_ne, var_nf);
    var_1 = (var_efcid >= var_0);
    if (var_1) {
        // if ctx_Jaref < 0.0:                                                                <L 684>
        var_3 = (var_ctx_Jaref < var_2);
        if (var_3) {
            // return _eval_pt_direct_alpha_zero(ctx_Jaref, ctx_jv, efc_D)                    <L 685>
            var_4 = _eval_pt_direct_alpha_zero_0(var_ctx_Jaref, var_ctx_jv, var_efc_D);
            return var_4;
        }
        // return wp.vec3(0.0)                                                                <L 686>
        var_6 = wp::vec_t<3, wp::float32>(var_5);
        return var_6;
    }
    // if efcid >= ne:                                                                        <L 689>
    var_7 = (var_efcid >= var_ne);
    if (var_7) {
        // f = efc_frictionloss[efcid]                                                        <L 690>
        var_8 = wp::address(var_efc_frictionloss, var_efcid);
        var_11 = wp::load(var_8, var_efc_frictionloss, var_10);
        var_9 = wp::copy(var_11);
        // rf = math.safe_div(f, efc_D)                                                       <L 691>
        var_12 = safe_div_0(var_9, var_efc_D);
        // return _eval_frictionloss_pt(ctx_Jaref, f, rf, ctx_jv, efc_D)                      <L 692>
        var_13 = _eval_frictionloss_pt_0(var_ctx_Jaref, var_9, var_12, var_ctx_jv, var_efc_D);
        return var_13;
    }
    // return _eval_pt_direct_alpha_zero(ctx_Jaref, ctx_jv, efc_D)                            <L 695>
    var_14 = _eval_pt_direct_alpha_zero_0(var_ctx_Jaref, var_ctx_jv, var_efc_D);
    return var_14;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:227
static wp::float32 _eval_pt_direct_cost_alpha_zero_0(
    wp::float32 var_jaref,
    wp::float32 var_d)
{
    //---------
    // primal vars
    const wp::float32 var_0 = 0.5;
    wp::float32 var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    //---------
    // forward
    // def _eval_pt_direct_cost_alpha_zero(jaref: float, d: float) -> float:                  <L 228>
    // return 0.5 * d * jaref * jaref                                                         <L 229>
    var_1 = wp::mul(var_0, var_d);
    var_2 = wp::mul(var_1, var_jaref);
    var_3 = wp::mul(var_2, var_jaref);
    return var_3;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:232
static wp::vec_t<3, wp::float32> _eval_pt_direct_shifted_0(
    wp::float32 var_jaref,
    wp::float32 var_jv,
    wp::float32 var_d,
    wp::float32 var_alpha,
    wp::float32 var_offset)
{
    //---------
    // primal vars
    wp::float32 var_0;
    wp::float32 var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    const wp::float32 var_4 = 0.5;
    wp::float32 var_5;
    wp::float32 var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::vec_t<3, wp::float32> var_11;
    //---------
    // forward
    // def _eval_pt_direct_shifted(jaref: float, jv: float, d: float, alpha: float, offset: float) -> wp.vec3:       <L 233>
    // jvD = jv * d                                                                           <L 235>
    var_0 = wp::mul(var_jv, var_d);
    // hessian = jv * jvD                                                                     <L 236>
    var_1 = wp::mul(var_jv, var_0);
    // alpha_h = alpha * hessian                                                              <L 237>
    var_2 = wp::mul(var_alpha, var_1);
    // return wp.vec3(alpha * (jvD * jaref + 0.5 * alpha_h) + offset, jvD * jaref + alpha_h, hessian)       <L 238>
    var_3 = wp::mul(var_0, var_jaref);
    var_5 = wp::mul(var_4, var_2);
    var_6 = wp::add(var_3, var_5);
    var_7 = wp::mul(var_alpha, var_6);
    var_8 = wp::add(var_7, var_offset);
    var_9 = wp::mul(var_0, var_jaref);
    var_10 = wp::add(var_9, var_2);
    var_11 = wp::vec_t<3, wp::float32>(var_8, var_10, var_1);
    return var_11;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:325
static wp::float32 _eval_frictionloss_cost_0(
    wp::float32 var_x,
    wp::float32 var_f,
    wp::float32 var_rf,
    wp::float32 var_d)
{
    //---------
    // primal vars
    bool var_0;
    wp::float32 var_1;
    bool var_2;
    bool var_3;
    const wp::float32 var_4 = 0.5;
    wp::float32 var_5;
    wp::float32 var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    bool var_9;
    const wp::float32 var_10 = -0.5;
    wp::float32 var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    const wp::float32 var_14 = -0.5;
    wp::float32 var_15;
    wp::float32 var_16;
    wp::float32 var_17;
    //---------
    // forward
    // def _eval_frictionloss_cost(x: float, f: float, rf: float, d: float) -> float:         <L 326>
    // if (-rf < x) and (x < rf):                                                             <L 327>
    var_1 = wp::neg(var_rf);
    var_2 = (var_1 < var_x);
    var_0 = var_2;
    if (var_0) {
        var_3 = (var_x < var_rf);
        var_0 = var_0 && var_3;
    }
    if (var_0) {
        // return 0.5 * d * x * x                                                             <L 328>
        var_5 = wp::mul(var_4, var_d);
        var_6 = wp::mul(var_5, var_x);
        var_7 = wp::mul(var_6, var_x);
        return var_7;
    }
    else {
        // elif x <= -rf:                                                                     <L 329>
        var_8 = wp::neg(var_rf);
        var_9 = (var_x <= var_8);
        if (var_9) {
            // return f * (-0.5 * rf - x)                                                     <L 330>
            var_11 = wp::mul(var_10, var_rf);
            var_12 = wp::sub(var_11, var_x);
            var_13 = wp::mul(var_f, var_12);
            return var_13;
        }
    }
    // return f * (-0.5 * rf + x)                                                             <L 331>
    var_15 = wp::mul(var_14, var_rf);
    var_16 = wp::add(var_15, var_x);
    var_17 = wp::mul(var_f, var_16);
    return var_17;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:308
static wp::vec_t<3, wp::float32> _shift_cost_0(
    wp::vec_t<3, wp::float32> var_pt,
    wp::float32 var_cost0)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    wp::float32 var_2;
    const wp::int32 var_3 = 1;
    wp::float32 var_4;
    const wp::int32 var_5 = 2;
    wp::float32 var_6;
    wp::vec_t<3, wp::float32> var_7;
    //---------
    // forward
    // def _shift_cost(pt: wp.vec3, cost0: float) -> wp.vec3:                                 <L 309>
    // return wp.vec3(pt[0] - cost0, pt[1], pt[2])                                            <L 310>
    var_1 = wp::extract(var_pt, var_0);
    var_2 = wp::sub(var_1, var_cost0);
    var_4 = wp::extract(var_pt, var_3);
    var_6 = wp::extract(var_pt, var_5);
    var_7 = wp::vec_t<3, wp::float32>(var_2, var_4, var_6);
    return var_7;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:574
static wp::vec_t<3, wp::float32> _compute_efc_eval_pt_pyramidal_0(
    wp::int32 var_efcid,
    wp::float32 var_alpha,
    wp::int32 var_ne,
    wp::int32 var_nf,
    wp::float32 var_efc_D,
    wp::array_t<wp::float32> var_efc_frictionloss,
    wp::float32 var_ctx_Jaref,
    wp::float32 var_ctx_jv)
{
    //---------
    // primal vars
    wp::int32 var_0;
    bool var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    const wp::float32 var_5 = 0.0;
    bool var_6;
    const wp::float32 var_7 = 0.0;
    wp::float32 var_8;
    wp::float32 var_9;
    const wp::float32 var_10 = 0.0;
    bool var_11;
    wp::vec_t<3, wp::float32> var_12;
    wp::float32 var_13;
    const wp::float32 var_14 = 0.0;
    const wp::float32 var_15 = 0.0;
    wp::vec_t<3, wp::float32> var_16;
    bool var_17;
    wp::float32* var_18;
    wp::float32 var_19;
    const wp::int32 var_20 = 1;
    wp::float32 var_21;
    wp::float32 var_22;
    wp::float32 var_23;
    wp::float32 var_24;
    wp::vec_t<3, wp::float32> var_25;
    wp::float32 var_26;
    wp::vec_t<3, wp::float32> var_27;
    wp::float32 var_28;
    const wp::float32 var_29 = 0.0;
    wp::vec_t<3, wp::float32> var_30;
    //---------
    // forward
    // def _compute_efc_eval_pt_pyramidal(                                                    <L 575>
    // if efcid >= ne + nf:                                                                   <L 591>
    var_0 = wp::add(var_ne, var_nf);
    var_1 = (var_efcid >= var_0);
    if (var_1) {
        // x = ctx_Jaref + alpha * ctx_jv                                                     <L 592>
        var_2 = wp::mul(var_alpha, var_ctx_jv);
        var_3 = wp::add(var_ctx_Jaref, var_2);
        // quad0 = _eval_pt_direct_cost_alpha_zero(ctx_Jaref, efc_D)                          <L 593>
        var_4 = _eval_pt_direct_cost_alpha_zero_0(var_ctx_Jaref, var_efc_D);
        // cost0 = wp.where(ctx_Jaref < 0.0, quad0, 0.0)                                      <L 594>
        var_6 = (var_ctx_Jaref < var_5);
        var_8 = wp::where(var_6, var_4, var_7);
        // offset = quad0 - cost0                                                             <L 597>
        var_9 = wp::sub(var_4, var_8);
        // if x < 0.0:                                                                        <L 598>
        var_11 = (var_3 < var_10);
        if (var_11) {
            // return _eval_pt_direct_shifted(ctx_Jaref, ctx_jv, efc_D, alpha, offset)        <L 599>
            var_12 = _eval_pt_direct_shifted_0(var_ctx_Jaref, var_ctx_jv, var_efc_D, var_alpha, var_9);
            return var_12;
        }
        // return wp.vec3(-cost0, 0.0, 0.0)                                                   <L 600>
        var_13 = wp::neg(var_8);
        var_16 = wp::vec_t<3, wp::float32>(var_13, var_14, var_15);
        return var_16;
    }
    // if efcid >= ne:                                                                        <L 603>
    var_17 = (var_efcid >= var_ne);
    if (var_17) {
        // f = efc_frictionloss[efcid]                                                        <L 604>
        var_18 = wp::address(var_efc_frictionloss, var_efcid);
        var_21 = wp::load(var_18, var_efc_frictionloss, var_20);
        var_19 = wp::copy(var_21);
        // x = ctx_Jaref + alpha * ctx_jv                                                     <L 605>
        var_22 = wp::mul(var_alpha, var_ctx_jv);
        var_23 = wp::add(var_ctx_Jaref, var_22);
        // rf = math.safe_div(f, efc_D)                                                       <L 606>
        var_24 = safe_div_0(var_19, var_efc_D);
        // return _shift_cost(_eval_frictionloss_pt(x, f, rf, ctx_jv, efc_D), _eval_frictionloss_cost(ctx_Jaref, f, rf, efc_D))       <L 607>
        var_25 = _eval_frictionloss_pt_0(var_23, var_19, var_24, var_ctx_jv, var_efc_D);
        var_26 = _eval_frictionloss_cost_0(var_ctx_Jaref, var_19, var_24, var_efc_D);
        var_27 = _shift_cost_0(var_25, var_26);
        return var_27;
    }
    var_28 = wp::where(var_17, var_23, var_3);
    // return _eval_pt_direct_shifted(ctx_Jaref, ctx_jv, efc_D, alpha, 0.0)                   <L 610>
    var_30 = _eval_pt_direct_shifted_0(var_ctx_Jaref, var_ctx_jv, var_efc_D, var_alpha, var_29);
    return var_30;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:282
static wp::vec_t<3, wp::float32> _eval_pt_0(
    wp::vec_t<3, wp::float32> var_quad,
    wp::float32 var_alpha)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 2;
    wp::float32 var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    const wp::int32 var_4 = 1;
    wp::float32 var_5;
    wp::float32 var_6;
    wp::float32 var_7;
    const wp::int32 var_8 = 0;
    wp::float32 var_9;
    wp::float32 var_10;
    const wp::float32 var_11 = 2.0;
    wp::float32 var_12;
    const wp::int32 var_13 = 1;
    wp::float32 var_14;
    wp::float32 var_15;
    const wp::float32 var_16 = 2.0;
    const wp::int32 var_17 = 2;
    wp::float32 var_18;
    wp::float32 var_19;
    wp::vec_t<3, wp::float32> var_20;
    //---------
    // forward
    // def _eval_pt(quad: wp.vec3, alpha: float) -> wp.vec3:                                  <L 283>
    // aq2 = alpha * quad[2]                                                                  <L 285>
    var_1 = wp::extract(var_quad, var_0);
    var_2 = wp::mul(var_alpha, var_1);
    // return wp.vec3(                                                                        <L 286>
    // alpha * aq2 + alpha * quad[1] + quad[0],                                               <L 287>
    var_3 = wp::mul(var_alpha, var_2);
    var_5 = wp::extract(var_quad, var_4);
    var_6 = wp::mul(var_alpha, var_5);
    var_7 = wp::add(var_3, var_6);
    var_9 = wp::extract(var_quad, var_8);
    var_10 = wp::add(var_7, var_9);
    // 2.0 * aq2 + quad[1],                                                                   <L 288>
    var_12 = wp::mul(var_11, var_2);
    var_14 = wp::extract(var_quad, var_13);
    var_15 = wp::add(var_12, var_14);
    // 2.0 * quad[2],                                                                         <L 289>
    var_18 = wp::extract(var_quad, var_17);
    var_19 = wp::mul(var_16, var_18);
    var_20 = wp::vec_t<3, wp::float32>(var_10, var_15, var_19);
    return var_20;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:259
static void _eval_pt_direct_shifted_3alphas_0(
    wp::float32 var_jaref,
    wp::float32 var_jv,
    wp::float32 var_d,
    wp::float32 var_lo_alpha,
    wp::float32 var_hi_alpha,
    wp::float32 var_mid_alpha,
    wp::float32 var_offset,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2)
{
    //---------
    // primal vars
    wp::float32 var_0;
    wp::float32 var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    wp::float32 var_5;
    const wp::float32 var_6 = 0.5;
    wp::float32 var_7;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::float32 var_11;
    wp::vec_t<3, wp::float32> var_12;
    const wp::float32 var_13 = 0.5;
    wp::float32 var_14;
    wp::float32 var_15;
    wp::float32 var_16;
    wp::float32 var_17;
    wp::float32 var_18;
    wp::vec_t<3, wp::float32> var_19;
    const wp::float32 var_20 = 0.5;
    wp::float32 var_21;
    wp::float32 var_22;
    wp::float32 var_23;
    wp::float32 var_24;
    wp::float32 var_25;
    wp::vec_t<3, wp::float32> var_26;
    //---------
    // forward
    // def _eval_pt_direct_shifted_3alphas(                                                   <L 260>
    // jvD = jv * d                                                                           <L 264>
    var_0 = wp::mul(var_jv, var_d);
    // grad0 = jvD * jaref                                                                    <L 265>
    var_1 = wp::mul(var_0, var_jaref);
    // hessian = jv * jvD                                                                     <L 266>
    var_2 = wp::mul(var_jv, var_0);
    // lo_ah = lo_alpha * hessian                                                             <L 267>
    var_3 = wp::mul(var_lo_alpha, var_2);
    // hi_ah = hi_alpha * hessian                                                             <L 268>
    var_4 = wp::mul(var_hi_alpha, var_2);
    // mid_ah = mid_alpha * hessian                                                           <L 269>
    var_5 = wp::mul(var_mid_alpha, var_2);
    // return (                                                                               <L 270>
    // wp.vec3(lo_alpha * (grad0 + 0.5 * lo_ah) + offset, grad0 + lo_ah, hessian),            <L 271>
    var_7 = wp::mul(var_6, var_3);
    var_8 = wp::add(var_1, var_7);
    var_9 = wp::mul(var_lo_alpha, var_8);
    var_10 = wp::add(var_9, var_offset);
    var_11 = wp::add(var_1, var_3);
    var_12 = wp::vec_t<3, wp::float32>(var_10, var_11, var_2);
    // wp.vec3(hi_alpha * (grad0 + 0.5 * hi_ah) + offset, grad0 + hi_ah, hessian),            <L 272>
    var_14 = wp::mul(var_13, var_4);
    var_15 = wp::add(var_1, var_14);
    var_16 = wp::mul(var_hi_alpha, var_15);
    var_17 = wp::add(var_16, var_offset);
    var_18 = wp::add(var_1, var_4);
    var_19 = wp::vec_t<3, wp::float32>(var_17, var_18, var_2);
    // wp.vec3(mid_alpha * (grad0 + 0.5 * mid_ah) + offset, grad0 + mid_ah, hessian),         <L 273>
    var_21 = wp::mul(var_20, var_5);
    var_22 = wp::add(var_1, var_21);
    var_23 = wp::mul(var_mid_alpha, var_22);
    var_24 = wp::add(var_23, var_offset);
    var_25 = wp::add(var_1, var_5);
    var_26 = wp::vec_t<3, wp::float32>(var_24, var_25, var_2);
    ret_0 = var_12;
    ret_1 = var_19;
    ret_2 = var_26;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:334
static wp::vec_t<3, wp::float32> _eval_frictionloss_pt_one_0(
    wp::float32 var_x,
    wp::float32 var_f,
    wp::float32 var_rf,
    wp::float32 var_half_d,
    wp::float32 var_jvD,
    wp::float32 var_hessian,
    wp::float32 var_f_jv)
{
    //---------
    // primal vars
    bool var_0;
    wp::float32 var_1;
    bool var_2;
    bool var_3;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    wp::vec_t<3, wp::float32> var_7;
    wp::float32 var_8;
    bool var_9;
    const wp::float32 var_10 = -0.5;
    wp::float32 var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::float32 var_14;
    const wp::float32 var_15 = 0.0;
    wp::vec_t<3, wp::float32> var_16;
    const wp::float32 var_17 = -0.5;
    wp::float32 var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    const wp::float32 var_21 = 0.0;
    wp::vec_t<3, wp::float32> var_22;
    //---------
    // forward
    // def _eval_frictionloss_pt_one(x: float, f: float, rf: float, half_d: float, jvD: float, hessian: float, f_jv: float) -> wp.vec3:       <L 335>
    // if (-rf < x) and (x < rf):                                                             <L 337>
    var_1 = wp::neg(var_rf);
    var_2 = (var_1 < var_x);
    var_0 = var_2;
    if (var_0) {
        var_3 = (var_x < var_rf);
        var_0 = var_0 && var_3;
    }
    if (var_0) {
        // return wp.vec3(half_d * x * x, jvD * x, hessian)                                   <L 338>
        var_4 = wp::mul(var_half_d, var_x);
        var_5 = wp::mul(var_4, var_x);
        var_6 = wp::mul(var_jvD, var_x);
        var_7 = wp::vec_t<3, wp::float32>(var_5, var_6, var_hessian);
        return var_7;
    }
    else {
        // elif x <= -rf:                                                                     <L 339>
        var_8 = wp::neg(var_rf);
        var_9 = (var_x <= var_8);
        if (var_9) {
            // return wp.vec3(f * (-0.5 * rf - x), -f_jv, 0.0)                                <L 340>
            var_11 = wp::mul(var_10, var_rf);
            var_12 = wp::sub(var_11, var_x);
            var_13 = wp::mul(var_f, var_12);
            var_14 = wp::neg(var_f_jv);
            var_16 = wp::vec_t<3, wp::float32>(var_13, var_14, var_15);
            return var_16;
        }
        else {
            // return wp.vec3(f * (-0.5 * rf + x), f_jv, 0.0)                                 <L 342>
            var_18 = wp::mul(var_17, var_rf);
            var_19 = wp::add(var_18, var_x);
            var_20 = wp::mul(var_f, var_19);
            var_22 = wp::vec_t<3, wp::float32>(var_20, var_f_jv, var_21);
            return var_22;
        }
    }
    return {};
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:345
static void _eval_frictionloss_pt_3alphas_0(
    wp::float32 var_x_lo,
    wp::float32 var_x_hi,
    wp::float32 var_x_mid,
    wp::float32 var_f,
    wp::float32 var_rf,
    wp::float32 var_jv,
    wp::float32 var_d,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2)
{
    //---------
    // primal vars
    wp::float32 var_0;
    const wp::float32 var_1 = 0.5;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    wp::vec_t<3, wp::float32> var_5;
    wp::vec_t<3, wp::float32> var_6;
    wp::vec_t<3, wp::float32> var_7;
    //---------
    // forward
    // def _eval_frictionloss_pt_3alphas(                                                     <L 346>
    // jvD = jv * d                                                                           <L 350>
    var_0 = wp::mul(var_jv, var_d);
    // half_d = 0.5 * d                                                                       <L 351>
    var_2 = wp::mul(var_1, var_d);
    // hessian = jv * jvD                                                                     <L 352>
    var_3 = wp::mul(var_jv, var_0);
    // f_jv = f * jv                                                                          <L 353>
    var_4 = wp::mul(var_f, var_jv);
    // return (                                                                               <L 354>
    // _eval_frictionloss_pt_one(x_lo, f, rf, half_d, jvD, hessian, f_jv),                    <L 355>
    var_5 = _eval_frictionloss_pt_one_0(var_x_lo, var_f, var_rf, var_2, var_0, var_3, var_4);
    // _eval_frictionloss_pt_one(x_hi, f, rf, half_d, jvD, hessian, f_jv),                    <L 356>
    var_6 = _eval_frictionloss_pt_one_0(var_x_hi, var_f, var_rf, var_2, var_0, var_3, var_4);
    // _eval_frictionloss_pt_one(x_mid, f, rf, half_d, jvD, hessian, f_jv),                   <L 357>
    var_7 = _eval_frictionloss_pt_one_0(var_x_mid, var_f, var_rf, var_2, var_0, var_3, var_4);
    ret_0 = var_5;
    ret_1 = var_6;
    ret_2 = var_7;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:742
static void _compute_efc_eval_pt_3alphas_pyramidal_0(
    wp::int32 var_efcid,
    wp::float32 var_lo_alpha,
    wp::float32 var_hi_alpha,
    wp::float32 var_mid_alpha,
    wp::int32 var_ne,
    wp::int32 var_nf,
    wp::float32 var_efc_D,
    wp::array_t<wp::float32> var_efc_frictionloss,
    wp::float32 var_ctx_Jaref,
    wp::float32 var_ctx_jv,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2)
{
    //---------
    // primal vars
    wp::int32 var_0;
    bool var_1;
    wp::float32 var_2;
    wp::float32 var_3;
    wp::float32 var_4;
    wp::float32 var_5;
    wp::float32 var_6;
    wp::float32 var_7;
    wp::float32 var_8;
    const wp::float32 var_9 = 0.0;
    bool var_10;
    const wp::float32 var_11 = 0.0;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::vec_t<3, wp::float32> var_14;
    wp::vec_t<3, wp::float32> var_15;
    wp::vec_t<3, wp::float32> var_16;
    wp::float32 var_17;
    const wp::float32 var_18 = 0.0;
    const wp::float32 var_19 = 0.0;
    wp::vec_t<3, wp::float32> var_20;
    const wp::float32 var_21 = 0.0;
    bool var_22;
    wp::vec_t<3, wp::float32> var_23;
    const wp::float32 var_24 = 0.0;
    bool var_25;
    wp::vec_t<3, wp::float32> var_26;
    const wp::float32 var_27 = 0.0;
    bool var_28;
    wp::vec_t<3, wp::float32> var_29;
    bool var_30;
    wp::float32 var_31;
    wp::float32 var_32;
    wp::float32 var_33;
    wp::float32 var_34;
    wp::float32 var_35;
    wp::float32 var_36;
    wp::float32* var_37;
    wp::float32 var_38;
    const wp::int32 var_39 = 1;
    wp::float32 var_40;
    wp::float32 var_41;
    wp::float32 var_42;
    wp::vec_t<3, wp::float32> var_43;
    wp::vec_t<3, wp::float32> var_44;
    wp::vec_t<3, wp::float32> var_45;
    wp::vec_t<3, wp::float32> var_46;
    wp::vec_t<3, wp::float32> var_47;
    wp::vec_t<3, wp::float32> var_48;
    wp::float32 var_49;
    wp::float32 var_50;
    wp::float32 var_51;
    wp::float32 var_52;
    const wp::float32 var_53 = 0.0;
    wp::vec_t<3, wp::float32> var_54;
    wp::vec_t<3, wp::float32> var_55;
    wp::vec_t<3, wp::float32> var_56;
    //---------
    // forward
    // def _compute_efc_eval_pt_3alphas_pyramidal(                                            <L 743>
    // if efcid >= ne + nf:                                                                   <L 762>
    var_0 = wp::add(var_ne, var_nf);
    var_1 = (var_efcid >= var_0);
    if (var_1) {
        // x_lo = ctx_Jaref + lo_alpha * ctx_jv                                               <L 763>
        var_2 = wp::mul(var_lo_alpha, var_ctx_jv);
        var_3 = wp::add(var_ctx_Jaref, var_2);
        // x_hi = ctx_Jaref + hi_alpha * ctx_jv                                               <L 764>
        var_4 = wp::mul(var_hi_alpha, var_ctx_jv);
        var_5 = wp::add(var_ctx_Jaref, var_4);
        // x_mid = ctx_Jaref + mid_alpha * ctx_jv                                             <L 765>
        var_6 = wp::mul(var_mid_alpha, var_ctx_jv);
        var_7 = wp::add(var_ctx_Jaref, var_6);
        // quad0 = _eval_pt_direct_cost_alpha_zero(ctx_Jaref, efc_D)                          <L 766>
        var_8 = _eval_pt_direct_cost_alpha_zero_0(var_ctx_Jaref, var_efc_D);
        // cost0 = wp.where(ctx_Jaref < 0.0, quad0, 0.0)                                      <L 767>
        var_10 = (var_ctx_Jaref < var_9);
        var_12 = wp::where(var_10, var_8, var_11);
        // offset = quad0 - cost0                                                             <L 769>
        var_13 = wp::sub(var_8, var_12);
        // pt_lo, pt_hi, pt_mid = _eval_pt_direct_shifted_3alphas(ctx_Jaref, ctx_jv, efc_D, lo_alpha, hi_alpha, mid_alpha, offset)       <L 770>
        _eval_pt_direct_shifted_3alphas_0(var_ctx_Jaref, var_ctx_jv, var_efc_D, var_lo_alpha, var_hi_alpha, var_mid_alpha, var_13, var_14, var_15, var_16);
        // inactive = wp.vec3(-cost0, 0.0, 0.0)                                               <L 771>
        var_17 = wp::neg(var_12);
        var_20 = wp::vec_t<3, wp::float32>(var_17, var_18, var_19);
        // return (                                                                           <L 772>
        // wp.where(x_lo < 0.0, pt_lo, inactive),                                             <L 773>
        var_22 = (var_3 < var_21);
        var_23 = wp::where(var_22, var_14, var_20);
        // wp.where(x_hi < 0.0, pt_hi, inactive),                                             <L 774>
        var_25 = (var_5 < var_24);
        var_26 = wp::where(var_25, var_15, var_20);
        // wp.where(x_mid < 0.0, pt_mid, inactive),                                           <L 775>
        var_28 = (var_7 < var_27);
        var_29 = wp::where(var_28, var_16, var_20);
        ret_0 = var_23;
        ret_1 = var_26;
        ret_2 = var_29;
        return;
    }
    // if efcid >= ne:                                                                        <L 779>
    var_30 = (var_efcid >= var_ne);
    if (var_30) {
        // x_lo = ctx_Jaref + lo_alpha * ctx_jv                                               <L 780>
        var_31 = wp::mul(var_lo_alpha, var_ctx_jv);
        var_32 = wp::add(var_ctx_Jaref, var_31);
        // x_hi = ctx_Jaref + hi_alpha * ctx_jv                                               <L 781>
        var_33 = wp::mul(var_hi_alpha, var_ctx_jv);
        var_34 = wp::add(var_ctx_Jaref, var_33);
        // x_mid = ctx_Jaref + mid_alpha * ctx_jv                                             <L 782>
        var_35 = wp::mul(var_mid_alpha, var_ctx_jv);
        var_36 = wp::add(var_ctx_Jaref, var_35);
        // f = efc_frictionloss[efcid]                                                        <L 783>
        var_37 = wp::address(var_efc_frictionloss, var_efcid);
        var_40 = wp::load(var_37, var_efc_frictionloss, var_39);
        var_38 = wp::copy(var_40);
        // rf = math.safe_div(f, efc_D)                                                       <L 784>
        var_41 = safe_div_0(var_38, var_efc_D);
        // cost0 = _eval_frictionloss_cost(ctx_Jaref, f, rf, efc_D)                           <L 785>
        var_42 = _eval_frictionloss_cost_0(var_ctx_Jaref, var_38, var_41, var_efc_D);
        // lo, hi, mid = _eval_frictionloss_pt_3alphas(x_lo, x_hi, x_mid, f, rf, ctx_jv, efc_D)       <L 786>
        _eval_frictionloss_pt_3alphas_0(var_32, var_34, var_36, var_38, var_41, var_ctx_jv, var_efc_D, var_43, var_44, var_45);
        // return (_shift_cost(lo, cost0), _shift_cost(hi, cost0), _shift_cost(mid, cost0))       <L 787>
        var_46 = _shift_cost_0(var_43, var_42);
        var_47 = _shift_cost_0(var_44, var_42);
        var_48 = _shift_cost_0(var_45, var_42);
        ret_0 = var_46;
        ret_1 = var_47;
        ret_2 = var_48;
        return;
    }
    var_49 = wp::where(var_30, var_32, var_3);
    var_50 = wp::where(var_30, var_34, var_5);
    var_51 = wp::where(var_30, var_36, var_7);
    var_52 = wp::where(var_30, var_42, var_12);
    // return _eval_pt_direct_shifted_3alphas(ctx_Jaref, ctx_jv, efc_D, lo_alpha, hi_alpha, mid_alpha, 0.0)       <L 790>
    _eval_pt_direct_shifted_3alphas_0(var_ctx_Jaref, var_ctx_jv, var_efc_D, var_lo_alpha, var_hi_alpha, var_mid_alpha, var_53, var_54, var_55, var_56);
    ret_0 = var_54;
    ret_1 = var_55;
    ret_2 = var_56;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:293
static void _eval_pt_3alphas_0(
    wp::vec_t<3, wp::float32> var_quad,
    wp::float32 var_lo_alpha,
    wp::float32 var_hi_alpha,
    wp::float32 var_mid_alpha,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2)
{
    //---------
    // primal vars
    const wp::int32 var_0 = 0;
    wp::float32 var_1;
    const wp::int32 var_2 = 1;
    wp::float32 var_3;
    const wp::int32 var_4 = 2;
    wp::float32 var_5;
    const wp::float32 var_6 = 2.0;
    wp::float32 var_7;
    wp::float32 var_8;
    wp::float32 var_9;
    wp::float32 var_10;
    wp::float32 var_11;
    wp::float32 var_12;
    wp::float32 var_13;
    wp::float32 var_14;
    const wp::float32 var_15 = 2.0;
    wp::float32 var_16;
    wp::float32 var_17;
    wp::vec_t<3, wp::float32> var_18;
    wp::float32 var_19;
    wp::float32 var_20;
    wp::float32 var_21;
    wp::float32 var_22;
    const wp::float32 var_23 = 2.0;
    wp::float32 var_24;
    wp::float32 var_25;
    wp::vec_t<3, wp::float32> var_26;
    wp::float32 var_27;
    wp::float32 var_28;
    wp::float32 var_29;
    wp::float32 var_30;
    const wp::float32 var_31 = 2.0;
    wp::float32 var_32;
    wp::float32 var_33;
    wp::vec_t<3, wp::float32> var_34;
    //---------
    // forward
    // def _eval_pt_3alphas(quad: wp.vec3, lo_alpha: float, hi_alpha: float, mid_alpha: float) -> tuple[wp.vec3, wp.vec3, wp.vec3]:       <L 294>
    // q0, q1, q2 = quad[0], quad[1], quad[2]                                                 <L 296>
    var_1 = wp::extract(var_quad, var_0);
    var_3 = wp::extract(var_quad, var_2);
    var_5 = wp::extract(var_quad, var_4);
    // hessian = 2.0 * q2                                                                     <L 297>
    var_7 = wp::mul(var_6, var_5);
    // lo_aq2 = lo_alpha * q2                                                                 <L 298>
    var_8 = wp::mul(var_lo_alpha, var_5);
    // hi_aq2 = hi_alpha * q2                                                                 <L 299>
    var_9 = wp::mul(var_hi_alpha, var_5);
    // mid_aq2 = mid_alpha * q2                                                               <L 300>
    var_10 = wp::mul(var_mid_alpha, var_5);
    // return (                                                                               <L 301>
    // wp.vec3(lo_alpha * lo_aq2 + lo_alpha * q1 + q0, 2.0 * lo_aq2 + q1, hessian),           <L 302>
    var_11 = wp::mul(var_lo_alpha, var_8);
    var_12 = wp::mul(var_lo_alpha, var_3);
    var_13 = wp::add(var_11, var_12);
    var_14 = wp::add(var_13, var_1);
    var_16 = wp::mul(var_15, var_8);
    var_17 = wp::add(var_16, var_3);
    var_18 = wp::vec_t<3, wp::float32>(var_14, var_17, var_7);
    // wp.vec3(hi_alpha * hi_aq2 + hi_alpha * q1 + q0, 2.0 * hi_aq2 + q1, hessian),           <L 303>
    var_19 = wp::mul(var_hi_alpha, var_9);
    var_20 = wp::mul(var_hi_alpha, var_3);
    var_21 = wp::add(var_19, var_20);
    var_22 = wp::add(var_21, var_1);
    var_24 = wp::mul(var_23, var_9);
    var_25 = wp::add(var_24, var_3);
    var_26 = wp::vec_t<3, wp::float32>(var_22, var_25, var_7);
    // wp.vec3(mid_alpha * mid_aq2 + mid_alpha * q1 + q0, 2.0 * mid_aq2 + q1, hessian),       <L 304>
    var_27 = wp::mul(var_mid_alpha, var_10);
    var_28 = wp::mul(var_mid_alpha, var_3);
    var_29 = wp::add(var_27, var_28);
    var_30 = wp::add(var_29, var_1);
    var_32 = wp::mul(var_31, var_10);
    var_33 = wp::add(var_32, var_3);
    var_34 = wp::vec_t<3, wp::float32>(var_30, var_33, var_7);
    ret_0 = var_18;
    ret_1 = var_26;
    ret_2 = var_34;
    return;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:207
static bool _in_bracket_0(
    wp::vec_t<3, wp::float32> var_x,
    wp::vec_t<3, wp::float32> var_y)
{
    //---------
    // primal vars
    bool var_0;
    bool var_1;
    const wp::int32 var_2 = 1;
    wp::float32 var_3;
    const wp::int32 var_4 = 1;
    wp::float32 var_5;
    bool var_6;
    const wp::int32 var_7 = 1;
    wp::float32 var_8;
    const wp::float32 var_9 = 0.0;
    bool var_10;
    bool var_11;
    const wp::int32 var_12 = 1;
    wp::float32 var_13;
    const wp::int32 var_14 = 1;
    wp::float32 var_15;
    bool var_16;
    const wp::int32 var_17 = 1;
    wp::float32 var_18;
    const wp::float32 var_19 = 0.0;
    bool var_20;
    //---------
    // forward
    // def _in_bracket(x: wp.vec3, y: wp.vec3) -> bool:                                       <L 208>
    // return (x[1] < y[1] and y[1] < 0.0) or (x[1] > y[1] and y[1] > 0.0)                    <L 209>
    var_3 = wp::extract(var_x, var_2);
    var_5 = wp::extract(var_y, var_4);
    var_6 = (var_3 < var_5);
    var_1 = var_6;
    if (var_1) {
        var_8 = wp::extract(var_y, var_7);
        var_10 = (var_8 < var_9);
        var_1 = var_1 && var_10;
    }
    var_0 = var_1;
    if (!var_0) {
        var_13 = wp::extract(var_x, var_12);
        var_15 = wp::extract(var_y, var_14);
        var_16 = (var_13 > var_15);
        var_11 = var_16;
        if (var_11) {
            var_18 = wp::extract(var_y, var_17);
            var_20 = (var_18 > var_19);
            var_11 = var_11 && var_20;
        }
        var_0 = var_0 || var_11;
    }
    return var_0;
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:954
static CUDA_CALLABLE void adj__linesearch_iterative_kernel__locals___syncthreads_0(
    )
{
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:212
static void adj__eval_pt_direct_alpha_zero_0(
    wp::float32 var_jaref,
    wp::float32 var_jv,
    wp::float32 var_d,
    wp::float32 & adj_jaref,
    wp::float32 & adj_jv,
    wp::float32 & adj_d,
    wp::vec_t<3, wp::float32> & adj_ret)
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


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:313
static void adj__eval_frictionloss_pt_0(
    wp::float32 var_x,
    wp::float32 var_f,
    wp::float32 var_rf,
    wp::float32 var_jv,
    wp::float32 var_d,
    wp::float32 & adj_x,
    wp::float32 & adj_f,
    wp::float32 & adj_rf,
    wp::float32 & adj_jv,
    wp::float32 & adj_d,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:670
static void adj__compute_efc_eval_pt_alpha_zero_pyramidal_0(
    wp::int32 var_efcid,
    wp::int32 var_ne,
    wp::int32 var_nf,
    wp::float32 var_efc_D,
    wp::array_t<wp::float32> var_efc_frictionloss,
    wp::float32 var_ctx_Jaref,
    wp::float32 var_ctx_jv,
    wp::int32 & adj_efcid,
    wp::int32 & adj_ne,
    wp::int32 & adj_nf,
    wp::float32 & adj_efc_D,
    wp::array_t<wp::float32> & adj_efc_frictionloss,
    wp::float32 & adj_ctx_Jaref,
    wp::float32 & adj_ctx_jv,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:227
static void adj__eval_pt_direct_cost_alpha_zero_0(
    wp::float32 var_jaref,
    wp::float32 var_d,
    wp::float32 & adj_jaref,
    wp::float32 & adj_d,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:232
static void adj__eval_pt_direct_shifted_0(
    wp::float32 var_jaref,
    wp::float32 var_jv,
    wp::float32 var_d,
    wp::float32 var_alpha,
    wp::float32 var_offset,
    wp::float32 & adj_jaref,
    wp::float32 & adj_jv,
    wp::float32 & adj_d,
    wp::float32 & adj_alpha,
    wp::float32 & adj_offset,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:325
static void adj__eval_frictionloss_cost_0(
    wp::float32 var_x,
    wp::float32 var_f,
    wp::float32 var_rf,
    wp::float32 var_d,
    wp::float32 & adj_x,
    wp::float32 & adj_f,
    wp::float32 & adj_rf,
    wp::float32 & adj_d,
    wp::float32 & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:308
static void adj__shift_cost_0(
    wp::vec_t<3, wp::float32> var_pt,
    wp::float32 var_cost0,
    wp::vec_t<3, wp::float32> & adj_pt,
    wp::float32 & adj_cost0,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:574
static void adj__compute_efc_eval_pt_pyramidal_0(
    wp::int32 var_efcid,
    wp::float32 var_alpha,
    wp::int32 var_ne,
    wp::int32 var_nf,
    wp::float32 var_efc_D,
    wp::array_t<wp::float32> var_efc_frictionloss,
    wp::float32 var_ctx_Jaref,
    wp::float32 var_ctx_jv,
    wp::int32 & adj_efcid,
    wp::float32 & adj_alpha,
    wp::int32 & adj_ne,
    wp::int32 & adj_nf,
    wp::float32 & adj_efc_D,
    wp::array_t<wp::float32> & adj_efc_frictionloss,
    wp::float32 & adj_ctx_Jaref,
    wp::float32 & adj_ctx_jv,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:282
static void adj__eval_pt_0(
    wp::vec_t<3, wp::float32> var_quad,
    wp::float32 var_alpha,
    wp::vec_t<3, wp::float32> & adj_quad,
    wp::float32 & adj_alpha,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:259
static void adj__eval_pt_direct_shifted_3alphas_0(
    wp::float32 var_jaref,
    wp::float32 var_jv,
    wp::float32 var_d,
    wp::float32 var_lo_alpha,
    wp::float32 var_hi_alpha,
    wp::float32 var_mid_alpha,
    wp::float32 var_offset,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::float32 & adj_jaref,
    wp::float32 & adj_jv,
    wp::float32 & adj_d,
    wp::float32 & adj_lo_alpha,
    wp::float32 & adj_hi_alpha,
    wp::float32 & adj_mid_alpha,
    wp::float32 & adj_offset,
    wp::vec_t<3, wp::float32> & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1,
    wp::vec_t<3, wp::float32> & adj_ret_2)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:334
static void adj__eval_frictionloss_pt_one_0(
    wp::float32 var_x,
    wp::float32 var_f,
    wp::float32 var_rf,
    wp::float32 var_half_d,
    wp::float32 var_jvD,
    wp::float32 var_hessian,
    wp::float32 var_f_jv,
    wp::float32 & adj_x,
    wp::float32 & adj_f,
    wp::float32 & adj_rf,
    wp::float32 & adj_half_d,
    wp::float32 & adj_jvD,
    wp::float32 & adj_hessian,
    wp::float32 & adj_f_jv,
    wp::vec_t<3, wp::float32> & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:345
static void adj__eval_frictionloss_pt_3alphas_0(
    wp::float32 var_x_lo,
    wp::float32 var_x_hi,
    wp::float32 var_x_mid,
    wp::float32 var_f,
    wp::float32 var_rf,
    wp::float32 var_jv,
    wp::float32 var_d,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::float32 & adj_x_lo,
    wp::float32 & adj_x_hi,
    wp::float32 & adj_x_mid,
    wp::float32 & adj_f,
    wp::float32 & adj_rf,
    wp::float32 & adj_jv,
    wp::float32 & adj_d,
    wp::vec_t<3, wp::float32> & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1,
    wp::vec_t<3, wp::float32> & adj_ret_2)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:742
static void adj__compute_efc_eval_pt_3alphas_pyramidal_0(
    wp::int32 var_efcid,
    wp::float32 var_lo_alpha,
    wp::float32 var_hi_alpha,
    wp::float32 var_mid_alpha,
    wp::int32 var_ne,
    wp::int32 var_nf,
    wp::float32 var_efc_D,
    wp::array_t<wp::float32> var_efc_frictionloss,
    wp::float32 var_ctx_Jaref,
    wp::float32 var_ctx_jv,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::int32 & adj_efcid,
    wp::float32 & adj_lo_alpha,
    wp::float32 & adj_hi_alpha,
    wp::float32 & adj_mid_alpha,
    wp::int32 & adj_ne,
    wp::int32 & adj_nf,
    wp::float32 & adj_efc_D,
    wp::array_t<wp::float32> & adj_efc_frictionloss,
    wp::float32 & adj_ctx_Jaref,
    wp::float32 & adj_ctx_jv,
    wp::vec_t<3, wp::float32> & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1,
    wp::vec_t<3, wp::float32> & adj_ret_2)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:293
static void adj__eval_pt_3alphas_0(
    wp::vec_t<3, wp::float32> var_quad,
    wp::float32 var_lo_alpha,
    wp::float32 var_hi_alpha,
    wp::float32 var_mid_alpha,
    wp::vec_t<3, wp::float32> & ret_0,
    wp::vec_t<3, wp::float32> & ret_1,
    wp::vec_t<3, wp::float32> & ret_2,
    wp::vec_t<3, wp::float32> & adj_quad,
    wp::float32 & adj_lo_alpha,
    wp::float32 & adj_hi_alpha,
    wp::float32 & adj_mid_alpha,
    wp::vec_t<3, wp::float32> & adj_ret_0,
    wp::vec_t<3, wp::float32> & adj_ret_1,
    wp::vec_t<3, wp::float32> & adj_ret_2)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}


// /work/wt/issue-14/.venv/lib/python3.11/site-packages/mujoco_warp/_src/solver.py:207
static void adj__in_bracket_0(
    wp::vec_t<3, wp::float32> var_x,
    wp::vec_t<3, wp::float32> var_y,
    wp::vec_t<3, wp::float32> & adj_x,
    wp::vec_t<3, wp::float32> & adj_y,
    bool & adj_ret)
{
	// reverse mode disabled (no backward-enabled kernel depends on this function)
}

struct wp_args__linesearch_iterative_kernel__locals__kernel_5cf45c44 {
    wp::int32 nv;
    wp::array_t<wp::float32> opt_tolerance;
    wp::array_t<wp::float32> opt_ls_tolerance;
    wp::array_t<wp::float32> opt_impratio_invsqrt;
    wp::array_t<wp::int32> ne_in;
    wp::array_t<wp::int32> nf_in;
    wp::array_t<wp::int32> nefc_in;
    wp::array_t<wp::float32> qfrc_smooth_in;
    wp::array_t<wp::vec_t<5, wp::float32>> contact_friction_in;
    wp::array_t<wp::int32> contact_dim_in;
    wp::array_t<wp::int32> contact_efc_address_in;
    wp::array_t<wp::int32> efc_type_in;
    wp::array_t<wp::int32> efc_id_in;
    wp::array_t<wp::int32> efc_J_rownnz_in;
    wp::array_t<wp::int32> efc_J_rowadr_in;
    wp::array_t<wp::int32> efc_J_colind_in;
    wp::array_t<wp::float32> efc_J_in;
    wp::array_t<wp::float32> efc_D_in;
    wp::array_t<wp::float32> efc_frictionloss_in;
    wp::int32 njmax_in;
    wp::array_t<wp::int32> nacon_in;
    wp::array_t<wp::float32> ctx_inertia_scale_in;
    wp::array_t<bool> ctx_search_unchanged_in;
    wp::array_t<wp::float32> ctx_Jaref_in;
    wp::array_t<wp::float32> ctx_search_in;
    wp::array_t<wp::float32> ctx_search_dot_in;
    wp::array_t<wp::float32> ctx_mv_in;
    wp::array_t<wp::float32> ctx_jv_in;
    wp::array_t<wp::vec_t<3, wp::float32>> ctx_quad_in;
    wp::array_t<bool> ctx_done_in;
    wp::array_t<wp::float32> qacc_out;
    wp::array_t<wp::float32> efc_Ma_out;
    wp::array_t<wp::int32> overflow_out;
    wp::array_t<wp::float32> ctx_Jaref_out;
    wp::array_t<wp::float32> ctx_jv_out;
    wp::array_t<wp::vec_t<3, wp::float32>> ctx_quad_out;
    wp::array_t<wp::float32> ctx_improvement_out;
    wp::array_t<wp::float32> ctx_alpha_out;
    wp::array_t<bool> ctx_ls_exhausted_out;
};


template <bool wp_linear_contiguous>
static void _linesearch_iterative_kernel__locals__kernel_5cf45c44_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__linesearch_iterative_kernel__locals__kernel_5cf45c44 *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::int32 var_nv = _wp_args->nv;
    wp::array_t<wp::float32> var_opt_tolerance = _wp_args->opt_tolerance;
    wp::array_t<wp::float32> var_opt_ls_tolerance = _wp_args->opt_ls_tolerance;
    wp::array_t<wp::float32> var_opt_impratio_invsqrt = _wp_args->opt_impratio_invsqrt;
    wp::array_t<wp::int32> var_ne_in = _wp_args->ne_in;
    wp::array_t<wp::int32> var_nf_in = _wp_args->nf_in;
    wp::array_t<wp::int32> var_nefc_in = _wp_args->nefc_in;
    wp::array_t<wp::float32> var_qfrc_smooth_in = _wp_args->qfrc_smooth_in;
    wp::array_t<wp::vec_t<5, wp::float32>> var_contact_friction_in = _wp_args->contact_friction_in;
    wp::array_t<wp::int32> var_contact_dim_in = _wp_args->contact_dim_in;
    wp::array_t<wp::int32> var_contact_efc_address_in = _wp_args->contact_efc_address_in;
    wp::array_t<wp::int32> var_efc_type_in = _wp_args->efc_type_in;
    wp::array_t<wp::int32> var_efc_id_in = _wp_args->efc_id_in;
    wp::array_t<wp::int32> var_efc_J_rownnz_in = _wp_args->efc_J_rownnz_in;
    wp::array_t<wp::int32> var_efc_J_rowadr_in = _wp_args->efc_J_rowadr_in;
    wp::array_t<wp::int32> var_efc_J_colind_in = _wp_args->efc_J_colind_in;
    wp::array_t<wp::float32> var_efc_J_in = _wp_args->efc_J_in;
    wp::array_t<wp::float32> var_efc_D_in = _wp_args->efc_D_in;
    wp::array_t<wp::float32> var_efc_frictionloss_in = _wp_args->efc_frictionloss_in;
    wp::int32 var_njmax_in = _wp_args->njmax_in;
    wp::array_t<wp::int32> var_nacon_in = _wp_args->nacon_in;
    wp::array_t<wp::float32> var_ctx_inertia_scale_in = _wp_args->ctx_inertia_scale_in;
    wp::array_t<bool> var_ctx_search_unchanged_in = _wp_args->ctx_search_unchanged_in;
    wp::array_t<wp::float32> var_ctx_Jaref_in = _wp_args->ctx_Jaref_in;
    wp::array_t<wp::float32> var_ctx_search_in = _wp_args->ctx_search_in;
    wp::array_t<wp::float32> var_ctx_search_dot_in = _wp_args->ctx_search_dot_in;
    wp::array_t<wp::float32> var_ctx_mv_in = _wp_args->ctx_mv_in;
    wp::array_t<wp::float32> var_ctx_jv_in = _wp_args->ctx_jv_in;
    wp::array_t<wp::vec_t<3, wp::float32>> var_ctx_quad_in = _wp_args->ctx_quad_in;
    wp::array_t<bool> var_ctx_done_in = _wp_args->ctx_done_in;
    wp::array_t<wp::float32> var_qacc_out = _wp_args->qacc_out;
    wp::array_t<wp::float32> var_efc_Ma_out = _wp_args->efc_Ma_out;
    wp::array_t<wp::int32> var_overflow_out = _wp_args->overflow_out;
    wp::array_t<wp::float32> var_ctx_Jaref_out = _wp_args->ctx_Jaref_out;
    wp::array_t<wp::float32> var_ctx_jv_out = _wp_args->ctx_jv_out;
    wp::array_t<wp::vec_t<3, wp::float32>> var_ctx_quad_out = _wp_args->ctx_quad_out;
    wp::array_t<wp::float32> var_ctx_improvement_out = _wp_args->ctx_improvement_out;
    wp::array_t<wp::float32> var_ctx_alpha_out = _wp_args->ctx_alpha_out;
    wp::array_t<bool> var_ctx_ls_exhausted_out = _wp_args->ctx_ls_exhausted_out;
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
    wp::int32* var_11;
    wp::int32 var_12;
    const wp::int32 var_13 = 1;
    wp::int32 var_14;
    wp::int32* var_15;
    wp::int32 var_16;
    const wp::int32 var_17 = 1;
    wp::int32 var_18;
    const bool var_19 = true;
    const bool var_20 = true;
    const bool var_21 = true;
    bool* var_22;
    bool var_23;
    const wp::int32 var_24 = 1;
    bool var_25;
    bool var_26;
    wp::int32 var_27;
    wp::range_t var_28;
    wp::int32 var_29;
    const wp::float32 var_30 = 0.0;
    wp::float32 var_31;
    const bool var_32 = false;
    wp::range_t var_33;
    wp::int32 var_34;
    wp::float32* var_35;
    wp::float32* var_36;
    wp::float32 var_37;
    const wp::int32 var_38 = 3;
    wp::float32 var_39;
    const wp::int32 var_40 = 2;
    wp::float32 var_41;
    wp::float32 var_42;
    const bool var_43 = false;
    wp::shape_t* var_44;
    const wp::int32 var_45 = 0;
    wp::int32 var_46;
    wp::shape_t var_47;
    wp::int32 var_48;
    wp::float32* var_49;
    wp::float32 var_50;
    const wp::int32 var_51 = 1;
    wp::float32 var_52;
    wp::shape_t* var_53;
    const wp::int32 var_54 = 0;
    wp::int32 var_55;
    wp::shape_t var_56;
    wp::int32 var_57;
    wp::float32* var_58;
    wp::float32 var_59;
    const wp::int32 var_60 = 1;
    wp::float32 var_61;
    wp::float32* var_62;
    wp::float32 var_63;
    const wp::int32 var_64 = 1;
    wp::float32 var_65;
    wp::float32 var_66;
    wp::float32 var_67;
    wp::float32* var_68;
    wp::float32 var_69;
    const wp::int32 var_70 = 1;
    wp::float32 var_71;
    const wp::float32 var_72 = 1e-06;
    wp::float32 var_73;
    const wp::float32 var_74 = 0.0;
    wp::vec_t<2, wp::float32> var_75;
    wp::int32 var_76;
    wp::range_t var_77;
    wp::int32 var_78;
    wp::float32* var_79;
    wp::float32 var_80;
    const wp::int32 var_81 = 2;
    wp::float32 var_82;
    wp::float32* var_83;
    wp::float32* var_84;
    wp::float32 var_85;
    const wp::int32 var_86 = 2;
    wp::float32 var_87;
    const wp::int32 var_88 = 2;
    wp::float32 var_89;
    wp::float32 var_90;
    const wp::float32 var_91 = 0.5;
    wp::float32 var_92;
    wp::float32* var_93;
    wp::float32 var_94;
    const wp::int32 var_95 = 2;
    wp::float32 var_96;
    wp::vec_t<2, wp::float32> var_97;
    wp::vec_t<2, wp::float32> var_98;
    wp::int32 var_99;
    wp::range_t var_100;
    wp::int32 var_101;
    wp::float32* var_102;
    wp::float32 var_103;
    const wp::int32 var_104 = 2;
    wp::float32 var_105;
    wp::float32* var_106;
    wp::float32 var_107;
    const wp::int32 var_108 = 2;
    wp::float32 var_109;
    wp::float32* var_110;
    wp::float32 var_111;
    const wp::int32 var_112 = 2;
    wp::float32 var_113;
    const wp::float32 var_114 = 0.5;
    wp::float32 var_115;
    wp::float32 var_116;
    wp::vec_t<2, wp::float32> var_117;
    wp::vec_t<2, wp::float32> var_118;
    const bool var_119 = true;
    wp::tile_register_t<wp::vec_t<2, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<1>>> var_120 = wp::tile_register_t<wp::vec_t<2, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<1>>>{};
    wp::tile_shared_t<wp::vec_t<2, wp::float32>,wp::tile_layout_strided_t<wp::tile_shape_t<1>, wp::tile_stride_t<1>>, true> var_121 = wp::tile_alloc_empty<wp::vec_t<2, wp::float32>,wp::tile_shape_t<1>,wp::tile_stride_t<1>,false>();
    const wp::int32 var_122 = 0;
    wp::vec_t<2, wp::float32> var_123;
    const wp::float32 var_124 = 0.0;
    const wp::int32 var_125 = 0;
    wp::float32 var_126;
    const wp::int32 var_127 = 1;
    wp::float32 var_128;
    wp::vec_t<3, wp::float32> var_129;
    const wp::float32 var_130 = 0.0;
    wp::vec_t<3, wp::float32> var_131;
    wp::int32 var_132;
    wp::int32 var_133;
    wp::range_t var_134;
    wp::int32 var_135;
    const bool var_136 = false;
    wp::float32* var_137;
    wp::array_t<wp::float32> var_138;
    wp::float32* var_139;
    wp::float32* var_140;
    wp::vec_t<3, wp::float32> var_141;
    const wp::int32 var_142 = 2;
    wp::float32 var_143;
    const wp::int32 var_144 = 2;
    wp::float32 var_145;
    const wp::int32 var_146 = 2;
    wp::float32 var_147;
    wp::vec_t<3, wp::float32> var_148;
    const bool var_149 = true;
    wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<1>>> var_150 = wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<1>>>{};
    wp::tile_shared_t<wp::vec_t<3, wp::float32>,wp::tile_layout_strided_t<wp::tile_shape_t<1>, wp::tile_stride_t<1>>, true> var_151 = wp::tile_alloc_empty<wp::vec_t<3, wp::float32>,wp::tile_shape_t<1>,wp::tile_stride_t<1>,false>();
    const wp::int32 var_152 = 0;
    wp::float32 var_153;
    const wp::int32 var_154 = 1;
    wp::float32 var_155;
    const wp::float32 var_156 = 2.0;
    const wp::int32 var_157 = 2;
    wp::float32 var_158;
    wp::float32 var_159;
    wp::vec_t<3, wp::float32> var_160;
    const wp::int32 var_161 = 0;
    wp::vec_t<3, wp::float32> var_162;
    wp::vec_t<3, wp::float32> var_163;
    const wp::float32 var_164 = 0.0;
    const wp::int32 var_165 = 1;
    wp::float32 var_166;
    const wp::int32 var_167 = 2;
    wp::float32 var_168;
    wp::vec_t<3, wp::float32> var_169;
    const wp::int32 var_170 = 0;
    wp::vec_t<3, wp::float32> var_171;
    const wp::float32 var_172 = 2.0;
    const wp::int32 var_173 = 0;
    wp::float32 var_174;
    const wp::float32 var_175 = 0.0;
    wp::float32 var_176;
    wp::float32 var_177;
    const wp::int32 var_178 = 2;
    wp::float32 var_179;
    const wp::float32 var_180 = 0.0;
    wp::float32 var_181;
    wp::float32 var_182;
    wp::float32 var_183;
    const wp::int32 var_184 = 1;
    wp::float32 var_185;
    wp::float32 var_186;
    wp::float32 var_187;
    const wp::float32 var_188 = 9.5367432e-07;
    wp::float32 var_189;
    wp::float32 var_190;
    const wp::float32 var_191 = 0.0;
    wp::float32 var_192;
    const bool var_193 = true;
    const wp::float32 var_194 = 1.0;
    const wp::int32 var_195 = 2;
    wp::float32 var_196;
    wp::float32 var_197;
    wp::float32 var_198;
    wp::float32 var_199;
    const wp::float32 var_200 = 0.0;
    wp::float32 var_201;
    const wp::float32 var_202 = 0.0;
    wp::float32 var_203;
    const wp::int32 var_204 = 1;
    wp::float32 var_205;
    wp::float32 var_206;
    wp::float32 var_207;
    bool var_208;
    const wp::int32 var_209 = 1;
    wp::float32 var_210;
    const wp::int32 var_211 = 2;
    wp::float32 var_212;
    wp::float32 var_213;
    wp::float32 var_214;
    const wp::float32 var_215 = 0.0;
    wp::vec_t<3, wp::float32> var_216;
    bool var_217;
    const wp::float32 var_218 = 0.0;
    wp::vec_t<3, wp::float32> var_219;
    wp::int32 var_220;
    wp::int32 var_221;
    wp::range_t var_222;
    wp::int32 var_223;
    const bool var_224 = false;
    wp::float32* var_225;
    wp::array_t<wp::float32> var_226;
    wp::float32* var_227;
    wp::float32* var_228;
    wp::vec_t<3, wp::float32> var_229;
    const wp::int32 var_230 = 2;
    wp::float32 var_231;
    const wp::int32 var_232 = 2;
    wp::float32 var_233;
    const wp::int32 var_234 = 2;
    wp::float32 var_235;
    wp::vec_t<3, wp::float32> var_236;
    const bool var_237 = true;
    wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<1>>> var_238 = wp::tile_register_t<wp::vec_t<3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<1>>>{};
    wp::tile_shared_t<wp::vec_t<3, wp::float32>,wp::tile_layout_strided_t<wp::tile_shape_t<1>, wp::tile_stride_t<1>>, true> var_239 = wp::tile_alloc_empty<wp::vec_t<3, wp::float32>,wp::tile_shape_t<1>,wp::tile_stride_t<1>,false>();
    wp::vec_t<3, wp::float32> var_240;
    const wp::int32 var_241 = 0;
    wp::vec_t<3, wp::float32> var_242;
    wp::vec_t<3, wp::float32> var_243;
    bool var_244;
    const wp::int32 var_245 = 1;
    wp::float32 var_246;
    wp::float32 var_247;
    bool var_248;
    const wp::int32 var_249 = 0;
    wp::float32 var_250;
    const wp::float32 var_251 = 0.0;
    bool var_252;
    const bool var_253 = true;
    wp::float32 var_254;
    const wp::int32 var_255 = 0;
    wp::float32 var_256;
    wp::float32 var_257;
    wp::float32 var_258;
    wp::float32 var_259;
    bool var_260;
    wp::int32 var_261;
    wp::float32 var_262;
    wp::float32 var_263;
    bool var_264;
    wp::vec_t<3, wp::float32> var_265;
    bool var_266;
    const wp::int32 var_267 = 1;
    wp::float32 var_268;
    const wp::int32 var_269 = 1;
    wp::float32 var_270;
    bool var_271;
    wp::vec_t<3, wp::float32> var_272;
    const wp::float32 var_273 = 0.0;
    wp::float32 var_274;
    wp::vec_t<3, wp::float32> var_275;
    const wp::float32 var_276 = 0.0;
    wp::float32 var_277;
    const wp::int32 var_278 = 50;
    wp::range_t var_279;
    wp::int32 var_280;
    const wp::int32 var_281 = 1;
    wp::float32 var_282;
    const wp::int32 var_283 = 2;
    wp::float32 var_284;
    wp::float32 var_285;
    wp::float32 var_286;
    const wp::int32 var_287 = 1;
    wp::float32 var_288;
    const wp::int32 var_289 = 2;
    wp::float32 var_290;
    wp::float32 var_291;
    wp::float32 var_292;
    const wp::float32 var_293 = 0.5;
    wp::float32 var_294;
    wp::float32 var_295;
    const wp::float32 var_296 = 0.0;
    wp::vec_t<3, wp::float32> var_297;
    const wp::float32 var_298 = 0.0;
    wp::vec_t<3, wp::float32> var_299;
    const wp::float32 var_300 = 0.0;
    wp::vec_t<3, wp::float32> var_301;
    wp::int32 var_302;
    wp::int32 var_303;
    wp::range_t var_304;
    wp::int32 var_305;
    const bool var_306 = false;
    wp::float32* var_307;
    wp::array_t<wp::float32> var_308;
    wp::float32* var_309;
    wp::float32* var_310;
    wp::vec_t<3, wp::float32> var_311;
    wp::vec_t<3, wp::float32> var_312;
    wp::vec_t<3, wp::float32> var_313;
    const wp::int32 var_314 = 2;
    wp::float32 var_315;
    const wp::int32 var_316 = 2;
    wp::float32 var_317;
    const wp::int32 var_318 = 2;
    wp::float32 var_319;
    wp::vec_t<3, wp::float32> var_320;
    wp::vec_t<3, wp::float32> var_321;
    wp::vec_t<3, wp::float32> var_322;
    const wp::int32 var_323 = 0;
    wp::float32 var_324;
    const wp::int32 var_325 = 0;
    wp::float32 var_326;
    const wp::int32 var_327 = 0;
    wp::float32 var_328;
    const wp::int32 var_329 = 1;
    wp::float32 var_330;
    const wp::int32 var_331 = 1;
    wp::float32 var_332;
    const wp::int32 var_333 = 1;
    wp::float32 var_334;
    const wp::int32 var_335 = 2;
    wp::float32 var_336;
    const wp::int32 var_337 = 2;
    wp::float32 var_338;
    const wp::int32 var_339 = 2;
    wp::float32 var_340;
    wp::mat_t<3, 3, wp::float32> var_341;
    const bool var_342 = true;
    wp::tile_register_t<wp::mat_t<3, 3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<1>>> var_343 = wp::tile_register_t<wp::mat_t<3, 3, wp::float32>,wp::tile_layout_register_t<wp::tile_shape_t<1>>>{};
    wp::tile_shared_t<wp::mat_t<3, 3, wp::float32>,wp::tile_layout_strided_t<wp::tile_shape_t<1>, wp::tile_stride_t<1>>, true> var_344 = wp::tile_alloc_empty<wp::mat_t<3, 3, wp::float32>,wp::tile_shape_t<1>,wp::tile_stride_t<1>,false>();
    const wp::int32 var_345 = 0;
    wp::mat_t<3, 3, wp::float32> var_346;
    wp::vec_t<3, wp::float32> var_347;
    wp::vec_t<3, wp::float32> var_348;
    wp::vec_t<3, wp::float32> var_349;
    const wp::int32 var_350 = 0;
    const wp::int32 var_351 = 0;
    wp::float32 var_352;
    const wp::int32 var_353 = 1;
    const wp::int32 var_354 = 0;
    wp::float32 var_355;
    const wp::int32 var_356 = 2;
    const wp::int32 var_357 = 0;
    wp::float32 var_358;
    wp::vec_t<3, wp::float32> var_359;
    wp::vec_t<3, wp::float32> var_360;
    const wp::int32 var_361 = 0;
    const wp::int32 var_362 = 1;
    wp::float32 var_363;
    const wp::int32 var_364 = 1;
    const wp::int32 var_365 = 1;
    wp::float32 var_366;
    const wp::int32 var_367 = 2;
    const wp::int32 var_368 = 1;
    wp::float32 var_369;
    wp::vec_t<3, wp::float32> var_370;
    wp::vec_t<3, wp::float32> var_371;
    const wp::int32 var_372 = 0;
    const wp::int32 var_373 = 2;
    wp::float32 var_374;
    const wp::int32 var_375 = 1;
    const wp::int32 var_376 = 2;
    wp::float32 var_377;
    const wp::int32 var_378 = 2;
    const wp::int32 var_379 = 2;
    wp::float32 var_380;
    wp::vec_t<3, wp::float32> var_381;
    wp::vec_t<3, wp::float32> var_382;
    bool var_383;
    const wp::int32 var_384 = 1;
    wp::float32 var_385;
    wp::float32 var_386;
    bool var_387;
    const wp::int32 var_388 = 0;
    wp::float32 var_389;
    const wp::float32 var_390 = 0.0;
    bool var_391;
    bool var_392;
    const wp::int32 var_393 = 1;
    wp::float32 var_394;
    wp::float32 var_395;
    bool var_396;
    const wp::int32 var_397 = 0;
    wp::float32 var_398;
    const wp::float32 var_399 = 0.0;
    bool var_400;
    bool var_401;
    const wp::int32 var_402 = 1;
    wp::float32 var_403;
    wp::float32 var_404;
    bool var_405;
    const wp::int32 var_406 = 0;
    wp::float32 var_407;
    const wp::float32 var_408 = 0.0;
    bool var_409;
    bool var_410;
    const bool var_411 = false;
    const bool var_412 = false;
    bool var_413;
    const wp::float32 var_414 = 10000000000.0;
    const wp::float32 var_415 = 10000000000.0;
    const wp::float32 var_416 = 0.0;
    const wp::float32 var_417 = 0.0;
    wp::vec_t<3, wp::float32> var_418;
    const wp::float32 var_419 = 0.0;
    wp::float32 var_420;
    bool var_421;
    const wp::int32 var_422 = 0;
    wp::float32 var_423;
    const wp::int32 var_424 = 0;
    wp::float32 var_425;
    bool var_426;
    wp::vec_t<3, wp::float32> var_427;
    wp::float32 var_428;
    wp::vec_t<3, wp::float32> var_429;
    wp::float32 var_430;
    bool var_431;
    const wp::int32 var_432 = 0;
    wp::float32 var_433;
    const wp::int32 var_434 = 0;
    wp::float32 var_435;
    bool var_436;
    wp::vec_t<3, wp::float32> var_437;
    wp::float32 var_438;
    wp::vec_t<3, wp::float32> var_439;
    wp::float32 var_440;
    bool var_441;
    const wp::int32 var_442 = 0;
    wp::float32 var_443;
    const wp::int32 var_444 = 0;
    wp::float32 var_445;
    bool var_446;
    wp::vec_t<3, wp::float32> var_447;
    wp::float32 var_448;
    wp::vec_t<3, wp::float32> var_449;
    wp::float32 var_450;
    wp::vec_t<3, wp::float32> var_451;
    wp::float32 var_452;
    wp::vec_t<3, wp::float32> var_453;
    wp::float32 var_454;
    bool var_455;
    wp::vec_t<3, wp::float32> var_456;
    wp::float32 var_457;
    bool var_458;
    wp::vec_t<3, wp::float32> var_459;
    wp::float32 var_460;
    bool var_461;
    wp::vec_t<3, wp::float32> var_462;
    wp::float32 var_463;
    bool var_464;
    bool var_465;
    bool var_466;
    bool var_467;
    const wp::int32 var_468 = 1;
    wp::float32 var_469;
    const wp::float32 var_470 = 0.0;
    bool var_471;
    const wp::int32 var_472 = 1;
    wp::float32 var_473;
    const wp::float32 var_474 = 0.0;
    bool var_475;
    wp::vec_t<3, wp::float32> var_476;
    wp::float32 var_477;
    bool var_478;
    wp::vec_t<3, wp::float32> var_479;
    wp::float32 var_480;
    bool var_481;
    wp::vec_t<3, wp::float32> var_482;
    wp::float32 var_483;
    bool var_484;
    wp::vec_t<3, wp::float32> var_485;
    wp::float32 var_486;
    wp::vec_t<3, wp::float32> var_487;
    wp::float32 var_488;
    bool var_489;
    bool var_490;
    bool var_491;
    bool var_492;
    bool var_493;
    bool var_494;
    bool var_495;
    const wp::int32 var_496 = 0;
    wp::float32 var_497;
    const wp::float32 var_498 = 0.0;
    bool var_499;
    const wp::int32 var_500 = 1;
    wp::float32 var_501;
    const wp::float32 var_502 = 0.0;
    bool var_503;
    const wp::int32 var_504 = 1;
    wp::float32 var_505;
    wp::float32 var_506;
    bool var_507;
    bool var_508;
    const wp::int32 var_509 = 0;
    wp::float32 var_510;
    const wp::float32 var_511 = 0.0;
    bool var_512;
    const wp::int32 var_513 = 1;
    wp::float32 var_514;
    const wp::float32 var_515 = 0.0;
    bool var_516;
    const wp::int32 var_517 = 1;
    wp::float32 var_518;
    bool var_519;
    bool var_520;
    const wp::int32 var_521 = 0;
    wp::float32 var_522;
    const wp::float32 var_523 = 0.0;
    bool var_524;
    const wp::int32 var_525 = 0;
    wp::float32 var_526;
    const wp::float32 var_527 = 0.0;
    bool var_528;
    const wp::int32 var_529 = 0;
    wp::float32 var_530;
    const wp::int32 var_531 = 0;
    wp::float32 var_532;
    bool var_533;
    wp::float32 var_534;
    const wp::int32 var_535 = 0;
    wp::float32 var_536;
    const wp::int32 var_537 = 0;
    wp::float32 var_538;
    wp::float32 var_539;
    wp::float32 var_540;
    wp::float32 var_541;
    wp::float32 var_542;
    bool var_543;
    const bool var_544 = true;
    wp::int32 var_545;
    wp::float32 var_546;
    wp::float32 var_547;
    wp::vec_t<3, wp::float32> var_548;
    wp::float32 var_549;
    wp::vec_t<3, wp::float32> var_550;
    wp::float32 var_551;
    wp::int32 var_552;
    wp::range_t var_553;
    wp::int32 var_554;
    wp::float32* var_555;
    wp::float32 var_556;
    const wp::int32 var_557 = 2;
    wp::float32 var_558;
    wp::float32 var_559;
    wp::float32* var_560;
    wp::float32 var_561;
    const wp::int32 var_562 = 2;
    wp::float32 var_563;
    wp::float32 var_564;
    wp::int32 var_565;
    wp::range_t var_566;
    wp::int32 var_567;
    wp::float32* var_568;
    wp::float32 var_569;
    const wp::int32 var_570 = 2;
    wp::float32 var_571;
    wp::float32 var_572;
    const wp::int32 var_573 = 0;
    bool var_574;
    const bool var_575 = true;
    wp::float32 var_576;
    bool var_577;
    bool var_578;
    const bool var_579 = true;
    const wp::str var_580 = "linesearch iterations limit reached - please increase ls_iterations beyond %u\nTo disable the print warning: m.opt.warn_overflow &= ~mjw.OverflowType.LS_ITERATIONS (or = 0 for all)\n";
    const wp::int32 var_581 = 50;
    const wp::int32 var_582 = 1024;
    wp::int32 var_583;
    //---------
    // forward
    // def kernel(                                                                            <L 970>
    // worldid, tid = wp.tid()                                                                <L 1016>
    builtin_tid2d(var_0, var_1);
    // if ctx_done_in[worldid]:                                                               <L 1018>
    var_2 = wp::address(var_ctx_done_in, var_0);
    var_4 = wp::load(var_2, var_ctx_done_in, var_3);
    if (var_4) {
        // return                                                                             <L 1019>
        return;
    }
    var_6 = wp::load(var_2, var_ctx_done_in, var_5);
    // ne = ne_in[worldid]                                                                    <L 1021>
    var_7 = wp::address(var_ne_in, var_0);
    var_10 = wp::load(var_7, var_ne_in, var_9);
    var_8 = wp::copy(var_10);
    // nf = nf_in[worldid]                                                                    <L 1022>
    var_11 = wp::address(var_nf_in, var_0);
    var_14 = wp::load(var_11, var_nf_in, var_13);
    var_12 = wp::copy(var_14);
    // nefc = wp.min(njmax_in, nefc_in[worldid])                                              <L 1023>
    var_15 = wp::address(var_nefc_in, var_0);
    var_18 = wp::load(var_15, var_nefc_in, var_17);
    var_16 = wp::min(var_njmax_in, var_18);
    // if wp.static(FUSE_JV):                                                                 <L 1027>
    // recompute_jv = True                                                                    <L 1028>
    // if wp.static(INCREMENTAL):                                                             <L 1029>
    // recompute_jv = not ctx_search_unchanged_in[worldid]                                    <L 1030>
    var_22 = wp::address(var_ctx_search_unchanged_in, var_0);
    var_25 = wp::load(var_22, var_ctx_search_unchanged_in, var_24);
    var_23 = wp::unot(var_25);
    // if recompute_jv:                                                                       <L 1031>
    var_26 = wp::copy(var_23);
    if (var_26) {
        // for efcid in range(tid, nefc, wp.block_dim()):                                     <L 1032>
        var_27 = builtin_block_dim();
        var_28 = wp::range(var_1, var_16, var_27);
        start_for_1:;
            if (iter_cmp(var_28) == 0) goto end_for_1;
            var_29 = wp::iter_next(var_28);
            // jv = float(0.0)                                                                <L 1033>
            var_31 = wp::float(var_30);
            // if wp.static(IS_SPARSE):                                                       <L 1034>
            // for i in range(nv):                                                            <L 1042>
            var_33 = wp::range(var_nv);
            start_for_3:;
                if (iter_cmp(var_33) == 0) goto end_for_3;
                var_34 = wp::iter_next(var_33);
                // jv += efc_J_in[worldid, efcid, i] * ctx_search_in[worldid, i]              <L 1043>
                var_35 = wp::address(var_efc_J_in, var_0, var_29, var_34);
                var_36 = wp::address(var_ctx_search_in, var_0, var_34);
                var_39 = wp::load(var_35, var_efc_J_in, var_38);
                var_41 = wp::load(var_36, var_ctx_search_in, var_40);
                var_37 = wp::mul(var_39, var_41);
                var_42 = wp::add(var_31, var_37);
                wp::assign(var_31, var_42);
                goto start_for_3;
            end_for_3:;
            // ctx_jv_out[worldid, efcid] = jv                                                <L 1044>
            wp::array_store(var_ctx_jv_out, var_0, var_29, var_31);
            goto start_for_1;
        end_for_1:;
    }
    // _syncthreads()  # ensure all jv values are written before reading                      <L 1046>
    _linesearch_iterative_kernel__locals___syncthreads_0();
    // if wp.static(IS_ELLIPTIC):                                                             <L 1051>
    // tolerance = opt_tolerance[worldid % opt_tolerance.shape[0]]                            <L 1129>
    var_44 = &(var_opt_tolerance.shape);
    var_47 = wp::load(var_44);
    var_46 = wp::extract(var_47, var_45);
    var_48 = wp::mod(var_0, var_46);
    var_49 = wp::address(var_opt_tolerance, var_48);
    var_52 = wp::load(var_49, var_opt_tolerance, var_51);
    var_50 = wp::copy(var_52);
    // ls_tolerance = opt_ls_tolerance[worldid % opt_ls_tolerance.shape[0]]                   <L 1130>
    var_53 = &(var_opt_ls_tolerance.shape);
    var_56 = wp::load(var_53);
    var_55 = wp::extract(var_56, var_54);
    var_57 = wp::mod(var_0, var_55);
    var_58 = wp::address(var_opt_ls_tolerance, var_57);
    var_61 = wp::load(var_58, var_opt_ls_tolerance, var_60);
    var_59 = wp::copy(var_61);
    // snorm = wp.sqrt(ctx_search_dot_in[worldid])                                            <L 1131>
    var_62 = wp::address(var_ctx_search_dot_in, var_0);
    var_65 = wp::load(var_62, var_ctx_search_dot_in, var_64);
    var_63 = wp::sqrt(var_65);
    // gtol = wp.max(tolerance * ls_tolerance * snorm / ctx_inertia_scale_in[worldid], 1e-6)       <L 1132>
    var_66 = wp::mul(var_50, var_59);
    var_67 = wp::mul(var_66, var_63);
    var_68 = wp::address(var_ctx_inertia_scale_in, var_0);
    var_71 = wp::load(var_68, var_ctx_inertia_scale_in, var_70);
    var_69 = wp::div(var_67, var_71);
    var_73 = wp::max(var_69, var_72);
    // local_gauss = wp.vec2(0.0)                                                             <L 1135>
    var_75 = wp::vec_t<2, wp::float32>(var_74);
    // for dofid in range(tid, nv, wp.block_dim()):                                           <L 1136>
    var_76 = builtin_block_dim();
    var_77 = wp::range(var_1, var_nv, var_76);
    start_for_5:;
        if (iter_cmp(var_77) == 0) goto end_for_5;
        var_78 = wp::iter_next(var_77);
        // search = ctx_search_in[worldid, dofid]                                             <L 1137>
        var_79 = wp::address(var_ctx_search_in, var_0, var_78);
        var_82 = wp::load(var_79, var_ctx_search_in, var_81);
        var_80 = wp::copy(var_82);
        // local_gauss += wp.vec2(                                                            <L 1138>
        // search * (efc_Ma_out[worldid, dofid] - qfrc_smooth_in[worldid, dofid]),            <L 1139>
        var_83 = wp::address(var_efc_Ma_out, var_0, var_78);
        var_84 = wp::address(var_qfrc_smooth_in, var_0, var_78);
        var_87 = wp::load(var_83, var_efc_Ma_out, var_86);
        var_89 = wp::load(var_84, var_qfrc_smooth_in, var_88);
        var_85 = wp::sub(var_87, var_89);
        var_90 = wp::mul(var_80, var_85);
        // 0.5 * search * ctx_mv_in[worldid, dofid],                                          <L 1140>
        var_92 = wp::mul(var_91, var_80);
        var_93 = wp::address(var_ctx_mv_in, var_0, var_78);
        var_96 = wp::load(var_93, var_ctx_mv_in, var_95);
        var_94 = wp::mul(var_92, var_96);
        var_97 = wp::vec_t<2, wp::float32>(var_90, var_94);
        // local_gauss += wp.vec2(                                                            <L 1138>
        var_98 = wp::add(var_75, var_97);
        wp::assign(var_75, var_98);
        goto start_for_5;
    end_for_5:;
    // for efcid in range(tid, ne, wp.block_dim()):                                           <L 1143>
    var_99 = builtin_block_dim();
    var_100 = wp::range(var_1, var_8, var_99);
    start_for_7:;
        if (iter_cmp(var_100) == 0) goto end_for_7;
        var_101 = wp::iter_next(var_100);
        // jv = ctx_jv_in[worldid, efcid]                                                     <L 1144>
        var_102 = wp::address(var_ctx_jv_in, var_0, var_101);
        var_105 = wp::load(var_102, var_ctx_jv_in, var_104);
        var_103 = wp::copy(var_105);
        // jvD = jv * efc_D_in[worldid, efcid]                                                <L 1145>
        var_106 = wp::address(var_efc_D_in, var_0, var_101);
        var_109 = wp::load(var_106, var_efc_D_in, var_108);
        var_107 = wp::mul(var_103, var_109);
        // local_gauss += wp.vec2(                                                            <L 1146>
        // jvD * ctx_Jaref_in[worldid, efcid],                                                <L 1147>
        var_110 = wp::address(var_ctx_Jaref_in, var_0, var_101);
        var_113 = wp::load(var_110, var_ctx_Jaref_in, var_112);
        var_111 = wp::mul(var_107, var_113);
        // 0.5 * jv * jvD,                                                                    <L 1148>
        var_115 = wp::mul(var_114, var_103);
        var_116 = wp::mul(var_115, var_107);
        var_117 = wp::vec_t<2, wp::float32>(var_111, var_116);
        // local_gauss += wp.vec2(                                                            <L 1146>
        var_118 = wp::add(var_75, var_117);
        wp::assign(var_31, var_103);
        wp::assign(var_75, var_118);
        goto start_for_7;
    end_for_7:;
    // gauss_tile = wp.tile(local_gauss, preserve_type=True)                                  <L 1151>
    var_120 = wp::tile<wp::vec_t<2, wp::float32>>(var_75);
    // gauss_sum = wp.tile_reduce(wp.add, gauss_tile)                                         <L 1152>
    var_121 = wp::tile_reduce(wp::add, var_120);
    // gauss_reduced = gauss_sum[0]                                                           <L 1153>
    var_123 = wp::tile_extract(var_121, var_122);
    // ctx_quad_gauss = wp.vec3(0.0, gauss_reduced[0], gauss_reduced[1])                      <L 1154>
    var_126 = wp::extract(var_123, var_125);
    var_128 = wp::extract(var_123, var_127);
    var_129 = wp::vec_t<3, wp::float32>(var_124, var_126, var_128);
    // local_p0 = wp.vec3(0.0)                                                                <L 1157>
    var_131 = wp::vec_t<3, wp::float32>(var_130);
    // for efcid in range(ne + tid, nefc, wp.block_dim()):                                    <L 1158>
    var_132 = wp::add(var_8, var_1);
    var_133 = builtin_block_dim();
    var_134 = wp::range(var_132, var_16, var_133);
    start_for_9:;
        if (iter_cmp(var_134) == 0) goto end_for_9;
        var_135 = wp::iter_next(var_134);
        // if wp.static(IS_ELLIPTIC):                                                         <L 1159>
        // local_p0 += _compute_efc_eval_pt_alpha_zero(                                       <L 1196>
        // efcid,                                                                             <L 1197>
        // ne,                                                                                <L 1198>
        // nf,                                                                                <L 1199>
        // efc_D_in[worldid, efcid],                                                          <L 1200>
        var_137 = wp::address(var_efc_D_in, var_0, var_135);
        // efc_frictionloss_in[worldid],                                                      <L 1201>
        var_138 = wp::view(var_efc_frictionloss_in, var_0);
        // ctx_Jaref_in[worldid, efcid],                                                      <L 1202>
        var_139 = wp::address(var_ctx_Jaref_in, var_0, var_135);
        // ctx_jv_in[worldid, efcid],                                                         <L 1203>
        var_140 = wp::address(var_ctx_jv_in, var_0, var_135);
        var_143 = wp::load(var_137, var_efc_D_in, var_142);
        var_145 = wp::load(var_139, var_ctx_Jaref_in, var_144);
        var_147 = wp::load(var_140, var_ctx_jv_in, var_146);
        var_141 = _compute_efc_eval_pt_alpha_zero_pyramidal_0(var_135, var_8, var_12, var_143, var_138, var_145, var_147);
        // local_p0 += _compute_efc_eval_pt_alpha_zero(                                       <L 1196>
        var_148 = wp::add(var_131, var_141);
        wp::assign(var_131, var_148);
        goto start_for_9;
    end_for_9:;
    // p0_tile = wp.tile(local_p0, preserve_type=True)                                        <L 1209>
    var_150 = wp::tile<wp::vec_t<3, wp::float32>>(var_131);
    // p0_sum = wp.tile_reduce(wp.add, p0_tile)                                               <L 1210>
    var_151 = wp::tile_reduce(wp::add, var_150);
    // p0 = wp.vec3(ctx_quad_gauss[0], ctx_quad_gauss[1], 2.0 * ctx_quad_gauss[2]) + p0_sum[0]       <L 1213>
    var_153 = wp::extract(var_129, var_152);
    var_155 = wp::extract(var_129, var_154);
    var_158 = wp::extract(var_129, var_157);
    var_159 = wp::mul(var_156, var_158);
    var_160 = wp::vec_t<3, wp::float32>(var_153, var_155, var_159);
    var_162 = wp::tile_extract(var_151, var_161);
    var_163 = wp::add(var_160, var_162);
    // p0_delta = wp.vec3(0.0, p0[1], p0[2])                                                  <L 1214>
    var_166 = wp::extract(var_163, var_165);
    var_168 = wp::extract(var_163, var_167);
    var_169 = wp::vec_t<3, wp::float32>(var_164, var_166, var_168);
    // rows = p0_sum[0]                                                                       <L 1224>
    var_171 = wp::tile_extract(var_151, var_170);
    // q1_abs = wp.sqrt(2.0 * wp.max(rows[0], 0.0) * wp.max(rows[2], 0.0)) + wp.abs(ctx_quad_gauss[1])       <L 1225>
    var_174 = wp::extract(var_171, var_173);
    var_176 = wp::max(var_174, var_175);
    var_177 = wp::mul(var_172, var_176);
    var_179 = wp::extract(var_171, var_178);
    var_181 = wp::max(var_179, var_180);
    var_182 = wp::mul(var_177, var_181);
    var_183 = wp::sqrt(var_182);
    var_185 = wp::extract(var_129, var_184);
    var_186 = wp::abs(var_185);
    var_187 = wp::add(var_183, var_186);
    // gtol_accept = wp.max(gtol, _ALPHA_NOISE_EPS * q1_abs)                                  <L 1228>
    var_189 = wp::mul(var_188, var_187);
    var_190 = wp::max(var_73, var_189);
    // noise_floor = float(0.0)                                                               <L 1230>
    var_192 = wp::float(var_191);
    // if wp.static(INCREMENTAL):                                                             <L 1231>
    // noise_floor = _ALPHA_NOISE_EPS * wp.max(1.0, math.safe_div(q1_abs, p0[2]))             <L 1232>
    var_196 = wp::extract(var_163, var_195);
    var_197 = safe_div_0(var_187, var_196);
    var_198 = wp::max(var_194, var_197);
    var_199 = wp::mul(var_188, var_198);
    // alpha = float(0.0)                                                                     <L 1234>
    var_201 = wp::float(var_200);
    // improvement = float(0.0)                                                               <L 1235>
    var_203 = wp::float(var_202);
    // ls_converged = wp.abs(p0[1]) < _ALPHA_NOISE_EPS * q1_abs                               <L 1238>
    var_205 = wp::extract(var_163, var_204);
    var_206 = wp::abs(var_205);
    var_207 = wp::mul(var_188, var_187);
    var_208 = (var_206 < var_207);
    // lo_alpha_in = -math.safe_div(p0[1], p0[2])                                             <L 1241>
    var_210 = wp::extract(var_163, var_209);
    var_212 = wp::extract(var_163, var_211);
    var_213 = safe_div_0(var_210, var_212);
    var_214 = wp::neg(var_213);
    // lo_in = wp.vec3(0.0)                                                                   <L 1242>
    var_216 = wp::vec_t<3, wp::float32>(var_215);
    // if not ls_converged:                                                                   <L 1244>
    var_217 = wp::unot(var_208);
    if (var_217) {
        // local_lo_in = wp.vec3(0.0)                                                         <L 1245>
        var_219 = wp::vec_t<3, wp::float32>(var_218);
        // for efcid in range(ne + tid, nefc, wp.block_dim()):                                <L 1246>
        var_220 = wp::add(var_8, var_1);
        var_221 = builtin_block_dim();
        var_222 = wp::range(var_220, var_16, var_221);
        start_for_11:;
            if (iter_cmp(var_222) == 0) goto end_for_11;
            var_223 = wp::iter_next(var_222);
            // if wp.static(IS_ELLIPTIC):                                                     <L 1247>
            // local_lo_in += _compute_efc_eval_pt(                                           <L 1285>
            // efcid,                                                                         <L 1286>
            // lo_alpha_in,                                                                   <L 1287>
            // ne,                                                                            <L 1288>
            // nf,                                                                            <L 1289>
            // efc_D_in[worldid, efcid],                                                      <L 1290>
            var_225 = wp::address(var_efc_D_in, var_0, var_223);
            // efc_frictionloss_in[worldid],                                                  <L 1291>
            var_226 = wp::view(var_efc_frictionloss_in, var_0);
            // ctx_Jaref_in[worldid, efcid],                                                  <L 1292>
            var_227 = wp::address(var_ctx_Jaref_in, var_0, var_223);
            // ctx_jv_in[worldid, efcid],                                                     <L 1293>
            var_228 = wp::address(var_ctx_jv_in, var_0, var_223);
            var_231 = wp::load(var_225, var_efc_D_in, var_230);
            var_233 = wp::load(var_227, var_ctx_Jaref_in, var_232);
            var_235 = wp::load(var_228, var_ctx_jv_in, var_234);
            var_229 = _compute_efc_eval_pt_pyramidal_0(var_223, var_214, var_8, var_12, var_231, var_226, var_233, var_235);
            // local_lo_in += _compute_efc_eval_pt(                                           <L 1285>
            var_236 = wp::add(var_219, var_229);
            wp::assign(var_219, var_236);
            goto start_for_11;
        end_for_11:;
        // lo_in_tile = wp.tile(local_lo_in, preserve_type=True)                              <L 1296>
        var_238 = wp::tile<wp::vec_t<3, wp::float32>>(var_219);
        // lo_in_sum = wp.tile_reduce(wp.add, lo_in_tile)                                     <L 1297>
        var_239 = wp::tile_reduce(wp::add, var_238);
        // lo_in = _eval_pt(ctx_quad_gauss, lo_alpha_in) + lo_in_sum[0]                       <L 1298>
        var_240 = _eval_pt_0(var_129, var_214);
        var_242 = wp::tile_extract(var_239, var_241);
        var_243 = wp::add(var_240, var_242);
        // if wp.abs(lo_in[1]) < gtol_accept and lo_in[0] < 0.0:                              <L 1301>
        var_246 = wp::extract(var_243, var_245);
        var_247 = wp::abs(var_246);
        var_248 = (var_247 < var_190);
        var_244 = var_248;
        if (var_244) {
            var_250 = wp::extract(var_243, var_249);
            var_252 = (var_250 < var_251);
            var_244 = var_244 && var_252;
        }
        if (var_244) {
            // ls_converged = True                                                            <L 1302>
            // alpha = lo_alpha_in                                                            <L 1303>
            var_254 = wp::copy(var_214);
            // improvement = -lo_in[0]                                                        <L 1304>
            var_256 = wp::extract(var_243, var_255);
            var_257 = wp::neg(var_256);
        }
        var_258 = wp::where(var_244, var_254, var_201);
        var_259 = wp::where(var_244, var_257, var_203);
        var_260 = wp::where(var_244, var_253, var_208);
    }
    var_261 = wp::where(var_217, var_223, var_135);
    var_262 = wp::where(var_217, var_258, var_201);
    var_263 = wp::where(var_217, var_259, var_203);
    var_264 = wp::where(var_217, var_260, var_208);
    var_265 = wp::where(var_217, var_243, var_216);
    // if not ls_converged:                                                                   <L 1307>
    var_266 = wp::unot(var_264);
    if (var_266) {
        // lo_less = lo_in[1] < p0[1]                                                         <L 1309>
        var_268 = wp::extract(var_265, var_267);
        var_270 = wp::extract(var_163, var_269);
        var_271 = (var_268 < var_270);
        // lo = wp.where(lo_less, lo_in, p0_delta)                                            <L 1310>
        var_272 = wp::where(var_271, var_265, var_169);
        // lo_alpha = wp.where(lo_less, lo_alpha_in, 0.0)                                     <L 1311>
        var_274 = wp::where(var_271, var_214, var_273);
        // hi = wp.where(lo_less, p0_delta, lo_in)                                            <L 1312>
        var_275 = wp::where(var_271, var_169, var_265);
        // hi_alpha = wp.where(lo_less, 0.0, lo_alpha_in)                                     <L 1313>
        var_277 = wp::where(var_271, var_276, var_214);
        // for _ in range(LS_ITERATIONS):                                                     <L 1315>
        var_279 = wp::range(var_278);
        start_for_13:;
            if (iter_cmp(var_279) == 0) goto end_for_13;
            var_280 = wp::iter_next(var_279);
            // lo_next_alpha = lo_alpha - math.safe_div(lo[1], lo[2])                         <L 1316>
            var_282 = wp::extract(var_272, var_281);
            var_284 = wp::extract(var_272, var_283);
            var_285 = safe_div_0(var_282, var_284);
            var_286 = wp::sub(var_274, var_285);
            // hi_next_alpha = hi_alpha - math.safe_div(hi[1], hi[2])                         <L 1317>
            var_288 = wp::extract(var_275, var_287);
            var_290 = wp::extract(var_275, var_289);
            var_291 = safe_div_0(var_288, var_290);
            var_292 = wp::sub(var_277, var_291);
            // mid_alpha = 0.5 * (lo_alpha + hi_alpha)                                        <L 1318>
            var_294 = wp::add(var_274, var_277);
            var_295 = wp::mul(var_293, var_294);
            // local_lo = wp.vec3(0.0)                                                        <L 1320>
            var_297 = wp::vec_t<3, wp::float32>(var_296);
            // local_hi = wp.vec3(0.0)                                                        <L 1321>
            var_299 = wp::vec_t<3, wp::float32>(var_298);
            // local_mid = wp.vec3(0.0)                                                       <L 1322>
            var_301 = wp::vec_t<3, wp::float32>(var_300);
            // for efcid in range(ne + tid, nefc, wp.block_dim()):                            <L 1324>
            var_302 = wp::add(var_8, var_1);
            var_303 = builtin_block_dim();
            var_304 = wp::range(var_302, var_16, var_303);
            start_for_15:;
                if (iter_cmp(var_304) == 0) goto end_for_15;
                var_305 = wp::iter_next(var_304);
                // if wp.static(IS_ELLIPTIC):                                                 <L 1325>
                // r_lo, r_hi, r_mid = _compute_efc_eval_pt_3alphas(                          <L 1365>
                // efcid,                                                                     <L 1366>
                // lo_next_alpha,                                                             <L 1367>
                // hi_next_alpha,                                                             <L 1368>
                // mid_alpha,                                                                 <L 1369>
                // ne,                                                                        <L 1370>
                // nf,                                                                        <L 1371>
                // efc_D_in[worldid, efcid],                                                  <L 1372>
                var_307 = wp::address(var_efc_D_in, var_0, var_305);
                // efc_frictionloss_in[worldid],                                              <L 1373>
                var_308 = wp::view(var_efc_frictionloss_in, var_0);
                // ctx_Jaref_in[worldid, efcid],                                              <L 1374>
                var_309 = wp::address(var_ctx_Jaref_in, var_0, var_305);
                // ctx_jv_in[worldid, efcid],                                                 <L 1375>
                var_310 = wp::address(var_ctx_jv_in, var_0, var_305);
                var_315 = wp::load(var_307, var_efc_D_in, var_314);
                var_317 = wp::load(var_309, var_ctx_Jaref_in, var_316);
                var_319 = wp::load(var_310, var_ctx_jv_in, var_318);
                _compute_efc_eval_pt_3alphas_pyramidal_0(var_305, var_286, var_292, var_295, var_8, var_12, var_315, var_308, var_317, var_319, var_311, var_312, var_313);
                // local_lo += r_lo                                                           <L 1377>
                var_320 = wp::add(var_297, var_311);
                // local_hi += r_hi                                                           <L 1378>
                var_321 = wp::add(var_299, var_312);
                // local_mid += r_mid                                                         <L 1379>
                var_322 = wp::add(var_301, var_313);
                wp::assign(var_297, var_320);
                wp::assign(var_299, var_321);
                wp::assign(var_301, var_322);
                goto start_for_15;
            end_for_15:;
            // local_combined = wp.mat33(                                                     <L 1382>
            // local_lo[0],                                                                   <L 1383>
            var_324 = wp::extract(var_297, var_323);
            // local_hi[0],                                                                   <L 1384>
            var_326 = wp::extract(var_299, var_325);
            // local_mid[0],                                                                  <L 1385>
            var_328 = wp::extract(var_301, var_327);
            // local_lo[1],                                                                   <L 1386>
            var_330 = wp::extract(var_297, var_329);
            // local_hi[1],                                                                   <L 1387>
            var_332 = wp::extract(var_299, var_331);
            // local_mid[1],                                                                  <L 1388>
            var_334 = wp::extract(var_301, var_333);
            // local_lo[2],                                                                   <L 1389>
            var_336 = wp::extract(var_297, var_335);
            // local_hi[2],                                                                   <L 1390>
            var_338 = wp::extract(var_299, var_337);
            // local_mid[2],                                                                  <L 1391>
            var_340 = wp::extract(var_301, var_339);
            var_341 = wp::mat_t<3, 3, wp::float32>(var_324, var_326, var_328, var_330, var_332, var_334, var_336, var_338, var_340);
            // combined_tile = wp.tile(local_combined, preserve_type=True)                    <L 1396>
            var_343 = wp::tile<wp::mat_t<3, 3, wp::float32>>(var_341);
            // combined_sum = wp.tile_reduce(wp.add, combined_tile)                           <L 1397>
            var_344 = wp::tile_reduce(wp::add, var_343);
            // result = combined_sum[0]                                                       <L 1398>
            var_346 = wp::tile_extract(var_344, var_345);
            // gauss_lo, gauss_hi, gauss_mid = _eval_pt_3alphas(ctx_quad_gauss, lo_next_alpha, hi_next_alpha, mid_alpha)       <L 1401>
            _eval_pt_3alphas_0(var_129, var_286, var_292, var_295, var_347, var_348, var_349);
            // lo_next = gauss_lo + wp.vec3(result[0, 0], result[1, 0], result[2, 0])         <L 1402>
            var_352 = wp::extract(var_346, var_350, var_351);
            var_355 = wp::extract(var_346, var_353, var_354);
            var_358 = wp::extract(var_346, var_356, var_357);
            var_359 = wp::vec_t<3, wp::float32>(var_352, var_355, var_358);
            var_360 = wp::add(var_347, var_359);
            // hi_next = gauss_hi + wp.vec3(result[0, 1], result[1, 1], result[2, 1])         <L 1403>
            var_363 = wp::extract(var_346, var_361, var_362);
            var_366 = wp::extract(var_346, var_364, var_365);
            var_369 = wp::extract(var_346, var_367, var_368);
            var_370 = wp::vec_t<3, wp::float32>(var_363, var_366, var_369);
            var_371 = wp::add(var_348, var_370);
            // mid = gauss_mid + wp.vec3(result[0, 2], result[1, 2], result[2, 2])            <L 1404>
            var_374 = wp::extract(var_346, var_372, var_373);
            var_377 = wp::extract(var_346, var_375, var_376);
            var_380 = wp::extract(var_346, var_378, var_379);
            var_381 = wp::vec_t<3, wp::float32>(var_374, var_377, var_380);
            var_382 = wp::add(var_349, var_381);
            // conv_lo = wp.abs(lo_next[1]) < gtol_accept and lo_next[0] < 0.0                <L 1407>
            var_385 = wp::extract(var_360, var_384);
            var_386 = wp::abs(var_385);
            var_387 = (var_386 < var_190);
            var_383 = var_387;
            if (var_383) {
                var_389 = wp::extract(var_360, var_388);
                var_391 = (var_389 < var_390);
                var_383 = var_383 && var_391;
            }
            // conv_hi = wp.abs(hi_next[1]) < gtol_accept and hi_next[0] < 0.0                <L 1408>
            var_394 = wp::extract(var_371, var_393);
            var_395 = wp::abs(var_394);
            var_396 = (var_395 < var_190);
            var_392 = var_396;
            if (var_392) {
                var_398 = wp::extract(var_371, var_397);
                var_400 = (var_398 < var_399);
                var_392 = var_392 && var_400;
            }
            // conv_mid = wp.abs(mid[1]) < gtol_accept and mid[0] < 0.0                       <L 1409>
            var_403 = wp::extract(var_382, var_402);
            var_404 = wp::abs(var_403);
            var_405 = (var_404 < var_190);
            var_401 = var_405;
            if (var_401) {
                var_407 = wp::extract(var_382, var_406);
                var_409 = (var_407 < var_408);
                var_401 = var_401 && var_409;
            }
            // converged = conv_lo or conv_hi or conv_mid                                     <L 1410>
            var_410 = var_383;
            if (!var_410) {
                var_410 = var_410 || var_392;
            }
            if (!var_410) {
                var_410 = var_410 || var_401;
            }
            // swap_lo = False                                                                <L 1411>
            // swap_hi = False                                                                <L 1412>
            // if converged:                                                                  <L 1413>
            var_413 = wp::copy(var_410);
            if (var_413) {
                // conv_pt = wp.vec3(types.MJ_MAXVAL, 0.0, 0.0)                               <L 1414>
                var_418 = wp::vec_t<3, wp::float32>(var_415, var_416, var_417);
                // conv_alpha = float(0.0)                                                    <L 1415>
                var_420 = wp::float(var_419);
                // if conv_lo and lo_next[0] < conv_pt[0]:                                    <L 1416>
                var_421 = var_383;
                if (var_421) {
                    var_423 = wp::extract(var_360, var_422);
                    var_425 = wp::extract(var_418, var_424);
                    var_426 = (var_423 < var_425);
                    var_421 = var_421 && var_426;
                }
                if (var_421) {
                    // conv_pt = lo_next                                                      <L 1417>
                    var_427 = wp::copy(var_360);
                    // conv_alpha = lo_next_alpha                                             <L 1418>
                    var_428 = wp::copy(var_286);
                }
                var_429 = wp::where(var_421, var_427, var_418);
                var_430 = wp::where(var_421, var_428, var_420);
                // if conv_hi and hi_next[0] < conv_pt[0]:                                    <L 1419>
                var_431 = var_392;
                if (var_431) {
                    var_433 = wp::extract(var_371, var_432);
                    var_435 = wp::extract(var_429, var_434);
                    var_436 = (var_433 < var_435);
                    var_431 = var_431 && var_436;
                }
                if (var_431) {
                    // conv_pt = hi_next                                                      <L 1420>
                    var_437 = wp::copy(var_371);
                    // conv_alpha = hi_next_alpha                                             <L 1421>
                    var_438 = wp::copy(var_292);
                }
                var_439 = wp::where(var_431, var_437, var_429);
                var_440 = wp::where(var_431, var_438, var_430);
                // if conv_mid and mid[0] < conv_pt[0]:                                       <L 1422>
                var_441 = var_401;
                if (var_441) {
                    var_443 = wp::extract(var_382, var_442);
                    var_445 = wp::extract(var_439, var_444);
                    var_446 = (var_443 < var_445);
                    var_441 = var_441 && var_446;
                }
                if (var_441) {
                    // conv_pt = mid                                                          <L 1423>
                    var_447 = wp::copy(var_382);
                    // conv_alpha = mid_alpha                                                 <L 1424>
                    var_448 = wp::copy(var_295);
                }
                var_449 = wp::where(var_441, var_447, var_439);
                var_450 = wp::where(var_441, var_448, var_440);
                // lo = conv_pt                                                               <L 1425>
                var_451 = wp::copy(var_449);
                // lo_alpha = conv_alpha                                                      <L 1426>
                var_452 = wp::copy(var_450);
                // hi = conv_pt                                                               <L 1427>
                var_453 = wp::copy(var_449);
                // hi_alpha = conv_alpha                                                      <L 1428>
                var_454 = wp::copy(var_450);
            }
            else {
                // swap_lo_lo_next = _in_bracket(lo, lo_next)                                 <L 1432>
                var_455 = _in_bracket_0(var_272, var_360);
                // lo = wp.where(swap_lo_lo_next, lo_next, lo)                                <L 1433>
                var_456 = wp::where(var_455, var_360, var_272);
                // lo_alpha = wp.where(swap_lo_lo_next, lo_next_alpha, lo_alpha)              <L 1434>
                var_457 = wp::where(var_455, var_286, var_274);
                // swap_lo_mid = _in_bracket(lo, mid)                                         <L 1435>
                var_458 = _in_bracket_0(var_456, var_382);
                // lo = wp.where(swap_lo_mid, mid, lo)                                        <L 1436>
                var_459 = wp::where(var_458, var_382, var_456);
                // lo_alpha = wp.where(swap_lo_mid, mid_alpha, lo_alpha)                      <L 1437>
                var_460 = wp::where(var_458, var_295, var_457);
                // swap_lo_hi_next = _in_bracket(lo, hi_next)                                 <L 1438>
                var_461 = _in_bracket_0(var_459, var_371);
                // lo = wp.where(swap_lo_hi_next, hi_next, lo)                                <L 1439>
                var_462 = wp::where(var_461, var_371, var_459);
                // lo_alpha = wp.where(swap_lo_hi_next, hi_next_alpha, lo_alpha)              <L 1440>
                var_463 = wp::where(var_461, var_292, var_460);
                // swap_lo = swap_lo_lo_next or swap_lo_mid or swap_lo_hi_next                <L 1441>
                var_464 = var_455;
                if (!var_464) {
                    var_464 = var_464 || var_458;
                }
                if (!var_464) {
                    var_464 = var_464 || var_461;
                }
                // swap_hi_hi_next = _in_bracket(hi, hi_next) or (hi[1] < 0.0 and hi_next[1] > 0.0)       <L 1446>
                var_466 = _in_bracket_0(var_275, var_371);
                var_465 = var_466;
                if (!var_465) {
                    var_469 = wp::extract(var_275, var_468);
                    var_471 = (var_469 < var_470);
                    var_467 = var_471;
                    if (var_467) {
                        var_473 = wp::extract(var_371, var_472);
                        var_475 = (var_473 > var_474);
                        var_467 = var_467 && var_475;
                    }
                    var_465 = var_465 || var_467;
                }
                // hi = wp.where(swap_hi_hi_next, hi_next, hi)                                <L 1447>
                var_476 = wp::where(var_465, var_371, var_275);
                // hi_alpha = wp.where(swap_hi_hi_next, hi_next_alpha, hi_alpha)              <L 1448>
                var_477 = wp::where(var_465, var_292, var_277);
                // swap_hi_mid = _in_bracket(hi, mid)                                         <L 1449>
                var_478 = _in_bracket_0(var_476, var_382);
                // hi = wp.where(swap_hi_mid, mid, hi)                                        <L 1450>
                var_479 = wp::where(var_478, var_382, var_476);
                // hi_alpha = wp.where(swap_hi_mid, mid_alpha, hi_alpha)                      <L 1451>
                var_480 = wp::where(var_478, var_295, var_477);
                // swap_hi_lo_next = _in_bracket(hi, lo_next)                                 <L 1452>
                var_481 = _in_bracket_0(var_479, var_360);
                // hi = wp.where(swap_hi_lo_next, lo_next, hi)                                <L 1453>
                var_482 = wp::where(var_481, var_360, var_479);
                // hi_alpha = wp.where(swap_hi_lo_next, lo_next_alpha, hi_alpha)              <L 1454>
                var_483 = wp::where(var_481, var_286, var_480);
                // swap_hi = swap_hi_hi_next or swap_hi_mid or swap_hi_lo_next                <L 1455>
                var_484 = var_465;
                if (!var_484) {
                    var_484 = var_484 || var_478;
                }
                if (!var_484) {
                    var_484 = var_484 || var_481;
                }
            }
            var_485 = wp::where(var_413, var_451, var_462);
            var_486 = wp::where(var_413, var_452, var_463);
            var_487 = wp::where(var_413, var_453, var_482);
            var_488 = wp::where(var_413, var_454, var_483);
            var_489 = wp::where(var_413, var_411, var_464);
            var_490 = wp::where(var_413, var_412, var_484);
            // ls_done = (                                                                    <L 1458>
            // converged                                                                      <L 1459>
            var_491 = var_410;
            if (!var_491) {
                // or (not swap_lo and not swap_hi)                                           <L 1460>
                var_493 = wp::unot(var_489);
                var_492 = var_493;
                if (var_492) {
                    var_494 = wp::unot(var_490);
                    var_492 = var_492 && var_494;
                }
                var_491 = var_491 || var_492;
            }
            if (!var_491) {
                // or (lo[0] < 0.0 and lo[1] < 0.0 and lo[1] > -gtol)                         <L 1461>
                var_497 = wp::extract(var_485, var_496);
                var_499 = (var_497 < var_498);
                var_495 = var_499;
                if (var_495) {
                    var_501 = wp::extract(var_485, var_500);
                    var_503 = (var_501 < var_502);
                    var_495 = var_495 && var_503;
                }
                if (var_495) {
                    var_505 = wp::extract(var_485, var_504);
                    var_506 = wp::neg(var_73);
                    var_507 = (var_505 > var_506);
                    var_495 = var_495 && var_507;
                }
                var_491 = var_491 || var_495;
            }
            if (!var_491) {
                // or (hi[0] < 0.0 and hi[1] > 0.0 and hi[1] < gtol)                          <L 1462>
                var_510 = wp::extract(var_487, var_509);
                var_512 = (var_510 < var_511);
                var_508 = var_512;
                if (var_508) {
                    var_514 = wp::extract(var_487, var_513);
                    var_516 = (var_514 > var_515);
                    var_508 = var_508 && var_516;
                }
                if (var_508) {
                    var_518 = wp::extract(var_487, var_517);
                    var_519 = (var_518 < var_73);
                    var_508 = var_508 && var_519;
                }
                var_491 = var_491 || var_508;
            }
            // improved = lo[0] < 0.0 or hi[0] < 0.0                                          <L 1466>
            var_522 = wp::extract(var_485, var_521);
            var_524 = (var_522 < var_523);
            var_520 = var_524;
            if (!var_520) {
                var_526 = wp::extract(var_487, var_525);
                var_528 = (var_526 < var_527);
                var_520 = var_520 || var_528;
            }
            // lo_better = lo[0] < hi[0]                                                      <L 1467>
            var_530 = wp::extract(var_485, var_529);
            var_532 = wp::extract(var_487, var_531);
            var_533 = (var_530 < var_532);
            // best_alpha = wp.where(lo_better, lo_alpha, hi_alpha)                           <L 1468>
            var_534 = wp::where(var_533, var_486, var_488);
            // best_delta = wp.where(lo_better, lo[0], hi[0])                                 <L 1469>
            var_536 = wp::extract(var_485, var_535);
            var_538 = wp::extract(var_487, var_537);
            var_539 = wp::where(var_533, var_536, var_538);
            // alpha = wp.where(improved, best_alpha, alpha)                                  <L 1470>
            var_540 = wp::where(var_520, var_534, var_262);
            // improvement = wp.where(improved, -best_delta, improvement)                     <L 1471>
            var_541 = wp::neg(var_539);
            var_542 = wp::where(var_520, var_541, var_263);
            // if ls_done:                                                                    <L 1473>
            var_543 = wp::copy(var_491);
            if (var_543) {
                // ls_converged = True                                                        <L 1474>
                // break                                                                      <L 1475>
                wp::assign(var_261, var_305);
                wp::assign(var_262, var_540);
                wp::assign(var_263, var_542);
                wp::assign(var_264, var_544);
                wp::assign(var_272, var_485);
                wp::assign(var_274, var_486);
                wp::assign(var_275, var_487);
                wp::assign(var_277, var_488);
                goto end_for_13;
            }
            var_545 = wp::where(var_543, var_261, var_305);
            var_546 = wp::where(var_543, var_262, var_540);
            var_547 = wp::where(var_543, var_263, var_542);
            var_548 = wp::where(var_543, var_272, var_485);
            var_549 = wp::where(var_543, var_274, var_486);
            var_550 = wp::where(var_543, var_275, var_487);
            var_551 = wp::where(var_543, var_277, var_488);
            wp::assign(var_261, var_545);
            wp::assign(var_262, var_546);
            wp::assign(var_263, var_547);
            wp::assign(var_272, var_548);
            wp::assign(var_274, var_549);
            wp::assign(var_275, var_550);
            wp::assign(var_277, var_551);
            goto start_for_13;
        end_for_13:;
    }
    // for dofid in range(tid, nv, wp.block_dim()):                                           <L 1478>
    var_552 = builtin_block_dim();
    var_553 = wp::range(var_1, var_nv, var_552);
    start_for_17:;
        if (iter_cmp(var_553) == 0) goto end_for_17;
        var_554 = wp::iter_next(var_553);
        // qacc_out[worldid, dofid] += alpha * ctx_search_in[worldid, dofid]                  <L 1479>
        var_555 = wp::address(var_ctx_search_in, var_0, var_554);
        var_558 = wp::load(var_555, var_ctx_search_in, var_557);
        var_556 = wp::mul(var_262, var_558);
        var_559 = wp::atomic_add(var_qacc_out, var_0, var_554, var_556);
        // efc_Ma_out[worldid, dofid] += alpha * ctx_mv_in[worldid, dofid]                    <L 1480>
        var_560 = wp::address(var_ctx_mv_in, var_0, var_554);
        var_563 = wp::load(var_560, var_ctx_mv_in, var_562);
        var_561 = wp::mul(var_262, var_563);
        var_564 = wp::atomic_add(var_efc_Ma_out, var_0, var_554, var_561);
        goto start_for_17;
    end_for_17:;
    // for efcid in range(tid, nefc, wp.block_dim()):                                         <L 1483>
    var_565 = builtin_block_dim();
    var_566 = wp::range(var_1, var_16, var_565);
    start_for_19:;
        if (iter_cmp(var_566) == 0) goto end_for_19;
        var_567 = wp::iter_next(var_566);
        // ctx_Jaref_out[worldid, efcid] += alpha * ctx_jv_in[worldid, efcid]                 <L 1484>
        var_568 = wp::address(var_ctx_jv_in, var_0, var_567);
        var_571 = wp::load(var_568, var_ctx_jv_in, var_570);
        var_569 = wp::mul(var_262, var_571);
        var_572 = wp::atomic_add(var_ctx_Jaref_out, var_0, var_567, var_569);
        goto start_for_19;
    end_for_19:;
    // if tid == 0:                                                                           <L 1486>
    var_574 = (var_1 == var_573);
    if (var_574) {
        // ctx_improvement_out[worldid] = improvement                                         <L 1487>
        wp::array_store(var_ctx_improvement_out, var_0, var_263);
        // ctx_alpha_out[worldid] = alpha                                                     <L 1488>
        wp::array_store(var_ctx_alpha_out, var_0, var_262);
        // if wp.static(INCREMENTAL):                                                         <L 1489>
        // ctx_ls_exhausted_out[worldid] = wp.abs(alpha) < noise_floor                        <L 1490>
        var_576 = wp::abs(var_262);
        var_577 = (var_576 < var_199);
        wp::array_store(var_ctx_ls_exhausted_out, var_0, var_577);
        // if not ls_converged:                                                               <L 1491>
        var_578 = wp::unot(var_264);
        if (var_578) {
            // if wp.static(bool(warn_overflow & OverflowType.LS_ITERATIONS)):                <L 1492>
            // wp.printf(                                                                     <L 1493>
            // "linesearch iterations limit reached - please increase ls_iterations beyond %u\n"       <L 1494>
            // wp.static(LS_ITERATIONS),                                                      <L 1496>
            printf(var_580, var_581);
            // wp.atomic_or(overflow_out, worldid, wp.static(OverflowType.LS_ITERATIONS))       <L 1498>
            var_583 = wp::atomic_or(var_overflow_out, var_0, var_582);
        }
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _linesearch_iterative_kernel__locals__kernel_5cf45c44_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__linesearch_iterative_kernel__locals__kernel_5cf45c44 *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _linesearch_iterative_kernel__locals__kernel_5cf45c44_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _linesearch_iterative_kernel__locals__kernel_5cf45c44_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _linesearch_iterative_kernel__locals__kernel_5cf45c44_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__linesearch_iterative_kernel__locals__kernel_5cf45c44 *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _linesearch_iterative_kernel__locals__kernel_5cf45c44_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _linesearch_iterative_kernel__locals__kernel_5cf45c44_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__linesearch_iterative_kernel__locals__kernel_5cf45c44 *_wp_args)
{
    _linesearch_iterative_kernel__locals__kernel_5cf45c44_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

