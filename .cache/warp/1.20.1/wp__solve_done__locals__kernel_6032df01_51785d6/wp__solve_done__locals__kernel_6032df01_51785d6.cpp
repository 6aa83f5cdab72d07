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

struct wp_args__solve_done__locals__kernel_e63b060a {
    wp::array_t<wp::float32> opt_tolerance;
    wp::int32 opt_iterations;
    wp::array_t<wp::float32> ctx_inertia_scale_in;
    wp::array_t<wp::float32> ctx_grad_dot_in;
    wp::array_t<wp::float32> ctx_newton_decrement_in;
    wp::array_t<wp::float32> ctx_improvement_in;
    wp::array_t<wp::float32> ctx_alpha_in;
    wp::array_t<bool> ctx_done_in;
    wp::array_t<wp::int32> solver_niter_out;
    wp::array_t<wp::int32> overflow_out;
    wp::array_t<wp::int32> nsolving_out;
    wp::array_t<bool> ctx_done_out;
};


template <bool wp_linear_contiguous>
static void _solve_done__locals__kernel_e63b060a_cpu_kernel_forward(
    wp::launch_bounds_t<1> dim,
    size_t task_index,
    wp_args__solve_done__locals__kernel_e63b060a *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;
    wp_args__solve_done__locals__kernel_e63b060a wp_contiguous_args;
    if constexpr (wp_linear_contiguous)
    {
        wp_contiguous_args = *_wp_args;
        wp_contiguous_args.opt_tolerance.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.ctx_inertia_scale_in.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.ctx_grad_dot_in.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.ctx_newton_decrement_in.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.ctx_improvement_in.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.ctx_alpha_in.strides[0] = sizeof(wp::float32);
        wp_contiguous_args.ctx_done_in.strides[0] = sizeof(bool);
        wp_contiguous_args.solver_niter_out.strides[0] = sizeof(wp::int32);
        wp_contiguous_args.overflow_out.strides[0] = sizeof(wp::int32);
        wp_contiguous_args.nsolving_out.strides[0] = sizeof(wp::int32);
        wp_contiguous_args.ctx_done_out.strides[0] = sizeof(bool);
        _wp_args = &wp_contiguous_args;
    }
    //---------
    // argument vars
    wp::array_t<wp::float32> var_opt_tolerance = _wp_args->opt_tolerance;
    wp::int32 var_opt_iterations = _wp_args->opt_iterations;
    wp::array_t<wp::float32> var_ctx_inertia_scale_in = _wp_args->ctx_inertia_scale_in;
    wp::array_t<wp::float32> var_ctx_grad_dot_in = _wp_args->ctx_grad_dot_in;
    wp::array_t<wp::float32> var_ctx_newton_decrement_in = _wp_args->ctx_newton_decrement_in;
    wp::array_t<wp::float32> var_ctx_improvement_in = _wp_args->ctx_improvement_in;
    wp::array_t<wp::float32> var_ctx_alpha_in = _wp_args->ctx_alpha_in;
    wp::array_t<bool> var_ctx_done_in = _wp_args->ctx_done_in;
    wp::array_t<wp::int32> var_solver_niter_out = _wp_args->solver_niter_out;
    wp::array_t<wp::int32> var_overflow_out = _wp_args->overflow_out;
    wp::array_t<wp::int32> var_nsolving_out = _wp_args->nsolving_out;
    wp::array_t<bool> var_ctx_done_out = _wp_args->ctx_done_out;
    //---------
    // primal vars
    wp::int32 var_0;
    bool* var_1;
    const wp::int32 var_2 = 1;
    bool var_3;
    const wp::int32 var_4 = 1;
    bool var_5;
    const wp::int32 var_6 = 1;
    wp::int32 var_7;
    wp::shape_t* var_8;
    const wp::int32 var_9 = 0;
    wp::int32 var_10;
    wp::shape_t var_11;
    wp::int32 var_12;
    wp::float32* var_13;
    wp::float32 var_14;
    const wp::int32 var_15 = 1;
    wp::float32 var_16;
    wp::float32* var_17;
    wp::float32 var_18;
    const wp::int32 var_19 = 1;
    wp::float32 var_20;
    wp::float32* var_21;
    wp::float32 var_22;
    const wp::int32 var_23 = 1;
    wp::float32 var_24;
    wp::float32* var_25;
    wp::float32 var_26;
    const wp::int32 var_27 = 1;
    wp::float32 var_28;
    wp::float32* var_29;
    wp::float32 var_30;
    const wp::int32 var_31 = 1;
    wp::float32 var_32;
    wp::float32 var_33;
    const wp::float32 var_34 = 0.5;
    wp::float32 var_35;
    wp::float32* var_36;
    wp::float32 var_37;
    const wp::int32 var_38 = 1;
    wp::float32 var_39;
    bool var_40;
    const wp::float32 var_41 = 0.0;
    bool var_42;
    bool var_43;
    const wp::float32 var_44 = 0.0;
    bool var_45;
    bool var_46;
    bool var_47;
    bool var_48;
    bool var_49;
    wp::int32* var_50;
    bool var_51;
    const wp::int32 var_52 = 1;
    wp::int32 var_53;
    bool var_54;
    bool var_55;
    wp::int32* var_56;
    bool var_57;
    const wp::int32 var_58 = 1;
    wp::int32 var_59;
    const bool var_60 = true;
    const wp::str var_61 = "solver iterations limit reached - please increase iterations beyond %u\nTo disable the print warning: m.opt.warn_overflow &= ~mjw.OverflowType.ITERATIONS (or = 0 for all)\n";
    wp::int32* var_62;
    const wp::int32 var_63 = 512;
    wp::int32 var_64;
    const wp::int32 var_65 = 1;
    wp::int32 var_66;
    const bool var_67 = true;
    const wp::int32 var_68 = 0;
    const wp::int32 var_69 = -1;
    wp::int32 var_70;
    //---------
    // forward
    // def kernel(                                                                            <L 4372>
    // worldid = wp.tid()                                                                     <L 4390>
    var_0 = builtin_tid1d();
    // if ctx_done_in[worldid]:                                                               <L 4392>
    var_1 = wp::address(var_ctx_done_in, var_0);
    var_3 = wp::load(var_1, var_ctx_done_in, var_2);
    if (var_3) {
        // return                                                                             <L 4393>
        return;
    }
    var_5 = wp::load(var_1, var_ctx_done_in, var_4);
    // solver_niter_out[worldid] += 1                                                         <L 4395>
    var_7 = wp::atomic_add(var_solver_niter_out, var_0, var_6);
    // tolerance = opt_tolerance[worldid % opt_tolerance.shape[0]]                            <L 4396>
    var_8 = &(var_opt_tolerance.shape);
    var_11 = wp::load(var_8);
    var_10 = wp::extract(var_11, var_9);
    var_12 = wp::mod(var_0, var_10);
    var_13 = wp::address(var_opt_tolerance, var_12);
    var_16 = wp::load(var_13, var_opt_tolerance, var_15);
    var_14 = wp::copy(var_16);
    // scale = ctx_inertia_scale_in[worldid]                                                  <L 4397>
    var_17 = wp::address(var_ctx_inertia_scale_in, var_0);
    var_20 = wp::load(var_17, var_ctx_inertia_scale_in, var_19);
    var_18 = wp::copy(var_20);
    // alpha = ctx_alpha_in[worldid]                                                          <L 4399>
    var_21 = wp::address(var_ctx_alpha_in, var_0);
    var_24 = wp::load(var_21, var_ctx_alpha_in, var_23);
    var_22 = wp::copy(var_24);
    // improvement = scale * ctx_improvement_in[worldid]                                      <L 4400>
    var_25 = wp::address(var_ctx_improvement_in, var_0);
    var_28 = wp::load(var_25, var_ctx_improvement_in, var_27);
    var_26 = wp::mul(var_18, var_28);
    // gradient = scale * wp.sqrt(ctx_grad_dot_in[worldid])                                   <L 4401>
    var_29 = wp::address(var_ctx_grad_dot_in, var_0);
    var_32 = wp::load(var_29, var_ctx_grad_dot_in, var_31);
    var_30 = wp::sqrt(var_32);
    var_33 = wp::mul(var_18, var_30);
    // model_improvement = scale * 0.5 * ctx_newton_decrement_in[worldid]                     <L 4402>
    var_35 = wp::mul(var_18, var_34);
    var_36 = wp::address(var_ctx_newton_decrement_in, var_0);
    var_39 = wp::load(var_36, var_ctx_newton_decrement_in, var_38);
    var_37 = wp::mul(var_35, var_39);
    // done = (                                                                               <L 4403>
    // (alpha == 0.0)                                                                         <L 4404>
    var_42 = (var_22 == var_41);
    var_40 = var_42;
    if (!var_40) {
        // or (improvement > 0.0 and improvement < tolerance)                                 <L 4405>
        var_45 = (var_26 > var_44);
        var_43 = var_45;
        if (var_43) {
            var_46 = (var_26 < var_14);
            var_43 = var_43 && var_46;
        }
        var_40 = var_40 || var_43;
    }
    if (!var_40) {
        // or (gradient < tolerance)                                                          <L 4406>
        var_47 = (var_33 < var_14);
        var_40 = var_40 || var_47;
    }
    if (!var_40) {
        // or (model_improvement < tolerance)                                                 <L 4407>
        var_48 = (var_37 < var_14);
        var_40 = var_40 || var_48;
    }
    // if done or solver_niter_out[worldid] == opt_iterations:                                <L 4409>
    var_49 = var_40;
    if (!var_49) {
        var_50 = wp::address(var_solver_niter_out, var_0);
        var_53 = wp::load(var_50, var_solver_niter_out, var_52);
        var_51 = (var_53 == var_opt_iterations);
        var_49 = var_49 || var_51;
    }
    if (var_49) {
        // if not done and solver_niter_out[worldid] == opt_iterations:                       <L 4412>
        var_55 = wp::unot(var_40);
        var_54 = var_55;
        if (var_54) {
            var_56 = wp::address(var_solver_niter_out, var_0);
            var_59 = wp::load(var_56, var_solver_niter_out, var_58);
            var_57 = (var_59 == var_opt_iterations);
            var_54 = var_54 && var_57;
        }
        if (var_54) {
            // if wp.static(bool(warn_overflow & OverflowType.ITERATIONS)):                   <L 4413>
            // wp.printf(                                                                     <L 4414>
            // "solver iterations limit reached - please increase iterations beyond %u\n"       <L 4415>
            // opt_iterations,                                                                <L 4417>
            printf(var_61, var_opt_iterations);
            // overflow_out[worldid] = overflow_out[worldid] | OverflowType.ITERATIONS        <L 4419>
            var_62 = wp::address(var_overflow_out, var_0);
            var_66 = wp::load(var_62, var_overflow_out, var_65);
            var_64 = wp::bit_or(var_66, var_63);
            wp::array_store(var_overflow_out, var_0, var_64);
        }
        // ctx_done_out[worldid] = True                                                       <L 4420>
        wp::array_store(var_ctx_done_out, var_0, var_67);
        // wp.atomic_add(nsolving_out, 0, -1)  # kernel_analyzer: ignore[atomic]              <L 4421>
        var_70 = wp::atomic_add(var_nsolving_out, var_68, var_69);
    }
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _solve_done__locals__kernel_e63b060a_cpu_forward_tasks(
    wp::launch_bounds_t<1> *dim,
    wp_args__solve_done__locals__kernel_e63b060a *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _solve_done__locals__kernel_e63b060a_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _solve_done__locals__kernel_e63b060a_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _solve_done__locals__kernel_e63b060a_cpu_forward_dispatch(
    wp::launch_bounds_t<1> *dim,
    wp_args__solve_done__locals__kernel_e63b060a *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    const bool wp_linear_contiguous = dim->coord_mult == 1 && dim->size <= 0x7fffffff
        && ((_wp_args->opt_tolerance.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->ctx_inertia_scale_in.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->ctx_grad_dot_in.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->ctx_newton_decrement_in.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->ctx_improvement_in.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->ctx_alpha_in.strides[0] == (int)sizeof(wp::float32)) & (_wp_args->ctx_done_in.strides[0] == (int)sizeof(bool)) & (_wp_args->solver_niter_out.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->overflow_out.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->nsolving_out.strides[0] == (int)sizeof(wp::int32)) & (_wp_args->ctx_done_out.strides[0] == (int)sizeof(bool)));
    if (wp_linear_contiguous)
        _solve_done__locals__kernel_e63b060a_cpu_forward_tasks<true>(dim, _wp_args);
    else
        _solve_done__locals__kernel_e63b060a_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _solve_done__locals__kernel_e63b060a_cpu_forward(
    wp::launch_bounds_t<1> *dim,
    wp_args__solve_done__locals__kernel_e63b060a *_wp_args)
{
    _solve_done__locals__kernel_e63b060a_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

