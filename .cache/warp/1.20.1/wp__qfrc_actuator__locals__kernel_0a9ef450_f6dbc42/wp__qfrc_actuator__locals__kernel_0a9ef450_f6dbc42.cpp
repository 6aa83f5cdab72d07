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

struct wp_args__qfrc_actuator__locals__kernel_2e89402f {
    wp::array_t<wp::int32> moment_rownnz_in;
    wp::array_t<wp::int32> moment_rowadr_in;
    wp::array_t<wp::int32> moment_colind_in;
    wp::array_t<wp::float32> actuator_moment_in;
    wp::array_t<wp::float32> actuator_force_in;
    wp::array_t<wp::float32> qfrc_actuator_out;
};


template <bool wp_linear_contiguous>
static void _qfrc_actuator__locals__kernel_2e89402f_cpu_kernel_forward(
    wp::launch_bounds_t<2> dim,
    size_t task_index,
    wp_args__qfrc_actuator__locals__kernel_2e89402f *_wp_args)
{
    static constexpr bool wp_linear_tid = wp_linear_contiguous;

    //---------
    // argument vars
    wp::array_t<wp::int32> var_moment_rownnz_in = _wp_args->moment_rownnz_in;
    wp::array_t<wp::int32> var_moment_rowadr_in = _wp_args->moment_rowadr_in;
    wp::array_t<wp::int32> var_moment_colind_in = _wp_args->moment_colind_in;
    wp::array_t<wp::float32> var_actuator_moment_in = _wp_args->actuator_moment_in;
    wp::array_t<wp::float32> var_actuator_force_in = _wp_args->actuator_force_in;
    wp::array_t<wp::float32> var_qfrc_actuator_out = _wp_args->qfrc_actuator_out;
    //---------
    // primal vars
    wp::int32 var_0;
    wp::int32 var_1;
    wp::int32* var_2;
    wp::int32 var_3;
    const wp::int32 var_4 = 2;
    wp::int32 var_5;
    wp::int32* var_6;
    wp::int32 var_7;
    const wp::int32 var_8 = 2;
    wp::int32 var_9;
    wp::float32* var_10;
    wp::float32 var_11;
    const wp::int32 var_12 = 2;
    wp::float32 var_13;
    wp::range_t var_14;
    wp::int32 var_15;
    wp::int32 var_16;
    wp::int32* var_17;
    wp::int32 var_18;
    const wp::int32 var_19 = 2;
    wp::int32 var_20;
    wp::float32* var_21;
    wp::float32 var_22;
    const wp::int32 var_23 = 2;
    wp::float32 var_24;
    wp::array_t<wp::float32> var_25;
    wp::float32 var_26;
    //---------
    // forward
    // def kernel(                                                                            <L 3223>
    // worldid, actid = wp.tid()                                                              <L 3233>
    builtin_tid2d(var_0, var_1);
    // rownnz = moment_rownnz_in[worldid, actid]                                              <L 3235>
    var_2 = wp::address(var_moment_rownnz_in, var_0, var_1);
    var_5 = wp::load(var_2, var_moment_rownnz_in, var_4);
    var_3 = wp::copy(var_5);
    // rowadr = moment_rowadr_in[worldid, actid]                                              <L 3236>
    var_6 = wp::address(var_moment_rowadr_in, var_0, var_1);
    var_9 = wp::load(var_6, var_moment_rowadr_in, var_8);
    var_7 = wp::copy(var_9);
    // act_force = actuator_force_in[worldid, actid]                                          <L 3237>
    var_10 = wp::address(var_actuator_force_in, var_0, var_1);
    var_13 = wp::load(var_10, var_actuator_force_in, var_12);
    var_11 = wp::copy(var_13);
    // for i in range(rownnz):                                                                <L 3239>
    var_14 = wp::range(var_3);
    start_for_0:;
        if (iter_cmp(var_14) == 0) goto end_for_0;
        var_15 = wp::iter_next(var_14);
        // sparseid = rowadr + i                                                              <L 3240>
        var_16 = wp::add(var_7, var_15);
        // colind = moment_colind_in[worldid, sparseid]                                       <L 3241>
        var_17 = wp::address(var_moment_colind_in, var_0, var_16);
        var_20 = wp::load(var_17, var_moment_colind_in, var_19);
        var_18 = wp::copy(var_20);
        // qfrc = actuator_moment_in[worldid, sparseid] * act_force                           <L 3242>
        var_21 = wp::address(var_actuator_moment_in, var_0, var_16);
        var_24 = wp::load(var_21, var_actuator_moment_in, var_23);
        var_22 = wp::mul(var_24, var_11);
        // wp.atomic_add(qfrc_actuator_out[worldid], colind, qfrc)                            <L 3243>
        var_25 = wp::view(var_qfrc_actuator_out, var_0);
        var_26 = wp::atomic_add(var_25, var_18, var_22);
        goto start_for_0;
    end_for_0:;
}



template <bool wp_linear_contiguous>
static WP_FORCEINLINE void _qfrc_actuator__locals__kernel_2e89402f_cpu_forward_tasks(
    wp::launch_bounds_t<2> *dim,
    wp_args__qfrc_actuator__locals__kernel_2e89402f *_wp_args)
{
    // Private launch state cannot alias stores through kernel array arguments.
    const auto bounds = *dim;
    auto args = *_wp_args;
    if constexpr (wp_linear_contiguous)
    {
        // A signed counter keeps array addresses affine after wp.tid() casts to int.
        for (int task_index = 0; task_index < (int)bounds.size; ++task_index)
        {
            _qfrc_actuator__locals__kernel_2e89402f_cpu_kernel_forward<wp_linear_contiguous>(bounds, (size_t)task_index, &args);
        }
    }
    else
    {
        for (size_t task_index = 0; task_index < bounds.size; ++task_index)
        {
            _qfrc_actuator__locals__kernel_2e89402f_cpu_kernel_forward<wp_linear_contiguous>(bounds, task_index, &args);
        }
    }
}

static WP_FORCEINLINE void _qfrc_actuator__locals__kernel_2e89402f_cpu_forward_dispatch(
    wp::launch_bounds_t<2> *dim,
    wp_args__qfrc_actuator__locals__kernel_2e89402f *_wp_args)
{
    wp::tile_shared_storage_t tile_mem;
#if defined(WP_ENABLE_TILES_IN_STACK_MEMORY)
    wp::shared_tile_storage = &tile_mem;
#endif

    _qfrc_actuator__locals__kernel_2e89402f_cpu_forward_tasks<false>(dim, _wp_args);
}

extern "C" {

// Python CPU entry points
WP_API void _qfrc_actuator__locals__kernel_2e89402f_cpu_forward(
    wp::launch_bounds_t<2> *dim,
    wp_args__qfrc_actuator__locals__kernel_2e89402f *_wp_args)
{
    _qfrc_actuator__locals__kernel_2e89402f_cpu_forward_dispatch(dim, _wp_args);
}

} // extern C

