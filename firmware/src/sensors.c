/* The board's sensors (sensors.h). */
#include "sensors.h"
#include "gps.h"
#include "hal/hal.h"
#include "ahrs.h"
#include "height.h"
#include "mavlink_cfg.h"
#include "mpu6000.h"
#include "ms5611.h"
#include "statustext.h"

void sensors_init(fc_t *fc)
{
    fc->board_id = hal_board_id(); /* the strap: which board this build sits on */
    fc->board_ok = fc->board_id == FW_BOARD_ID;
    if (!fc->board_ok) status_post(fc, EV_BOARD_MISMATCH, 0);
#if FW_BOARD_HAS_MPU6000
    mpu6000_init(fc);
    ahrs_init(fc);
#endif
#if FW_BOARD_HAS_MS5611
    ms5611_init(fc);
    height_init(fc);
#endif
#if FW_BOARD_HAS_NEO6M
    gps_init(fc); /* USART1 listening: the receiver is met in the sensors task */
#endif
}

uint8_t sensors_unlock_refusal(const fc_t *fc)
{
    if (!fc->board_ok) return EV_BOARD_MISMATCH;
#if FW_BOARD_HAS_MPU6000
    if (!mpu6000_ready(fc)) return EV_UNLOCK_SENSORS; /* failed, or still coming up */
#endif
#if FW_BOARD_HAS_MS5611
    if (!ms5611_ready(fc) || ms5611_failed(fc) || !height_usable(fc)) return EV_UNLOCK_SENSORS;
#endif
#if FW_BOARD_HAS_MPU6000
    uint8_t why = ahrs_unlock_refusal(fc); /* ArduPilot's pre-arm checks: the gyro calibrated, the estimate settled */
    if (why) return why;
#endif
    return 0;
}

#if FW_BOARD_HAS_SPI
void sensors_fast(fc_t *fc)
{
#if FW_BOARD_HAS_MPU6000
    mpu6000_step(fc);
    ahrs_step(fc);
#else
    (void)fc;
#endif
}

/* the MPU-6000 is the first IMU, the ADXL335 the second (SCALED_IMU2), the MS5611 the baro */
void sensors_sys_status(const fc_t *fc, uint32_t *present, uint32_t *enabled, uint32_t *health)
{
    (void)fc;
    /* present: on the board; enabled: in use (not while it comes up, so a station can tell
     * starting from failed); health: a fresh sample now */
    uint32_t p = MAV_SYS_STATUS_SENSOR_3D_ACCEL2, e = p, h = p;
#if FW_BOARD_HAS_MPU6000
    const uint32_t imu = MAV_SYS_STATUS_SENSOR_3D_GYRO | MAV_SYS_STATUS_SENSOR_3D_ACCEL;
    p |= imu;
    if (!mpu6000_starting(fc)) e |= imu;
    if (mpu6000_ready(fc)) h |= imu;
#endif
#if FW_BOARD_HAS_MS5611
    p |= MAV_SYS_STATUS_SENSOR_ABSOLUTE_PRESSURE;
    if (!ms5611_starting(fc)) e |= MAV_SYS_STATUS_SENSOR_ABSOLUTE_PRESSURE;
    if (ms5611_ready(fc) && !ms5611_failed(fc)) h |= MAV_SYS_STATUS_SENSOR_ABSOLUTE_PRESSURE;
#endif
    *present = p;
    *enabled = e;
    *health = h;
}
#endif
