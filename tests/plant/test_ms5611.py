"""The MS5611 model (sil/plant/ms5611.py) against its datasheet (DA5611-01BA03_011) and AN520:
the compensation's worked example, its second order, the raw D1/D2 round trip through it, the
OSR's RMS noise, the standard atmosphere, the PROM and its CRC-4."""
import math

import numpy as np
import pytest

from hexsil.sil.plant import Plant, PlantConfig, kernel as K, ms5611, parts

T = parts.load_table()
EXAMPLE_C = (40127, 36924, 23317, 23282, 33464, 28312)


def test_the_datasheets_worked_example():
    """Flow chart example: D1 9085466, D2 8569150 -> dT 2366, TEMP 2007 (20.07 degC), P 100009 (1000.09 mbar)."""
    assert T.prom_c == EXAMPLE_C
    assert 8569150 - EXAMPLE_C[4] * 256 == 2366
    assert ms5611.compensate(9085466, 8569150, EXAMPLE_C) == (2007, 100009)


def test_second_order_below_20_and_below_minus_15_degc():
    """Below 20 degC T2 = dT^2 / 2^31, OFF2 = 5 (TEMP - 2000)^2 / 2, SENS2 = 5 (TEMP - 2000)^2 / 4;
    below -15 degC OFF2 += 7 (TEMP + 1500)^2, SENS2 += 11 (TEMP + 1500)^2 / 2."""
    c = EXAMPLE_C
    d2 = c[4] * 256 - 1_000_000                 # dT = -1e6: TEMP1 = 2000 - 3375 = -1375 (-13.75 degC)
    dt = -1_000_000
    temp1 = 2000 + ms5611._div(dt * c[5], 2 ** 23)
    t2 = ms5611._div(dt * dt, 2 ** 31)
    temp, _ = ms5611.compensate(9085466, d2, c)
    assert temp == temp1 - t2 and t2 == 465
    # the -15 degC branch changes P, not TEMP's T2
    d2_cold = c[4] * 256 - 1_200_000
    temp_c, p_cold = ms5611.compensate(9085466, d2_cold, c)
    dt = -1_200_000
    temp1 = 2000 + ms5611._div(dt * c[5], 2 ** 23)
    assert temp1 < -1500 and temp_c == temp1 - ms5611._div(dt * dt, 2 ** 31)
    off = c[1] * 2 ** 16 + ms5611._div(c[3] * dt, 2 ** 7) - (ms5611._div(5 * (temp1 - 2000) ** 2, 2)
                                                             + 7 * (temp1 + 1500) ** 2)
    sens = c[0] * 2 ** 15 + ms5611._div(c[2] * dt, 2 ** 8) - (ms5611._div(5 * (temp1 - 2000) ** 2, 4)
                                                              + ms5611._div(11 * (temp1 + 1500) ** 2, 2))
    assert p_cold == ms5611._div(ms5611._div(9085466 * sens, 2 ** 21) - off, 2 ** 15)


def plant_at(airframe, alt, ambient, **kw):
    p = Plant(airframe, PlantConfig(world="ideal", board="gyro", mount="seat", ambient_c=ambient,
                                    initial_position_ned=(0, 0, -alt), **kw))
    p._P[K.P_MS_PSIG:K.P_MS_PSIG + 5] = 0.0              # noise off: the inversion alone
    p._P[K.P_MS_TSIG:K.P_MS_TSIG + 5] = 0.0
    return p


@pytest.mark.parametrize("alt, ambient", [(0.0, 20.0), (0.0, 35.0), (500.0, 5.0), (3000.0, -25.0), (120.0, 19.9)])
def test_raw_words_round_trip_through_the_compensation(airframe, alt, ambient):
    """The D1, D2 the model gives compensate back to its true pressure (ISA at alt) and board
    temperature within the flow chart's integer resolution (0.01 mbar, 0.01 degC), both orders."""
    p = plant_at(airframe, alt, ambient)
    p.advance(0.01)
    _, (d1, d2), _ = p.part_words()
    temp, pres = ms5611.compensate(d1, d2, T.prom_c)
    assert temp == pytest.approx(100 * p._AUX[K.A_BOARD_T], abs=1.01)
    want = 101325.0 * (1 - 2.25577e-5 * alt) ** 5.25588
    assert pres == pytest.approx(want, abs=1.01)


def test_standard_atmosphere_home_altitude_and_qnh(airframe):
    """ISA at sea level is QNH; 1000 m up is 898.75 hPa (ICAO table); home altitude adds to the height."""
    p = plant_at(airframe, 0.0, 20.0)
    assert ms5611.pressure_pa(p._X, p._P) == pytest.approx(101325.0)
    q = plant_at(airframe, 0.0, 20.0, home=(-35.363261, 149.165230, 1000.0, 0.0), qnh_hpa=1013.25)
    assert ms5611.pressure_pa(q._X, q._P) == pytest.approx(89875.0, abs=5.0)


@pytest.mark.parametrize("osr", range(5))
def test_osr_rms_noise_as_the_datasheet(airframe, osr):
    """Resolution RMS 0.065 / 0.042 / 0.027 / 0.018 / 0.012 mbar and 0.012 ... 0.002 degC: the std of
    2,000 compensated conversions within 10 % (and at least the flow chart's 0.01 quantum)."""
    p = Plant(airframe, PlantConfig(world="ideal", board="gyro", mount="seat", seed=osr))
    p.set_part_config(bytes((0, 0, 0, 0, 0x40, osr, osr, 0)))
    ps, ts = [], []
    for _ in range(2000):
        p.advance_steps(2)
        _, (d1, d2), _ = p.part_words()
        ps.append(_pressure_with_true_d2(p, d1))                     # the pressure's noise alone: D2 true
        # TEMP without its integer cut, less the board's (warming) temperature
        ts.append(2000 + (d2 - T.prom_c[4] * 256) * T.prom_c[5] / 2 ** 23 - 100 * p._AUX[K.A_BOARD_T])
    sp = np.std(ps) / 100.0                                          # mbar
    st = np.std(ts) / 100.0                                          # degC
    assert sp == pytest.approx(T.pressure_rms_mbar[osr], rel=0.1)
    assert st == pytest.approx(T.temperature_rms_c[osr], rel=0.1)


def _pressure_with_true_d2(p, d1):
    """P from D1 with the noiseless D2 of the board's temperature (so only D1's noise shows)."""
    kt = T.prom_c[5] / 2 ** 23
    d2 = round(T.prom_c[4] * 256 + (100 * p._AUX[K.A_BOARD_T] - 2000) / kt)
    return ms5611.compensate(d1, d2, T.prom_c)[1]


def test_prom_words_and_crc4():
    """Word 0, C1..C6, word 7 = serial << 8 | CRC-4 (AN520: computed with word 7's low byte 0);
    a flipped bit anywhere in words 0-6 or word 7's high byte changes the CRC."""
    w = ms5611.prom_words(EXAMPLE_C, serial=0x5A)
    assert w[1:7] == EXAMPLE_C and w[0] == 0 and w[7] >> 8 == 0x5A
    assert w[7] & 0xF == ms5611.crc4(w) and (w[7] >> 4) & 0xF == 0
    for word in range(8):
        for bit in range(16 if word < 7 else 8):
            bad = list(w)
            bad[word] ^= 1 << (bit if word < 7 else bit + 8)
            assert ms5611.crc4(bad) != w[7] & 0xF, (word, bit)
    with pytest.raises(ValueError):
        ms5611.prom_words((70000, *EXAMPLE_C[1:]))


def test_the_plants_prom_ideal_and_realistic(airframe):
    ideal = Plant(airframe, PlantConfig(world="ideal", board="gyro", seed=1)).ms5611_prom()
    assert ideal[1:7] == EXAMPLE_C and ideal[7] & 0xF == ms5611.crc4(ideal)
    for seed in range(1, 6):
        w = Plant(airframe, PlantConfig(board="gyro", seed=seed)).ms5611_prom()
        assert w[7] & 0xF == ms5611.crc4(w)
        assert w[1:7] != EXAMPLE_C
        for c, e in zip(w[1:7], EXAMPLE_C):
            assert abs(c - e) <= math.ceil(T.prom_coefficient_limit * e)
    with pytest.raises(ValueError, match="no MS5611"):
        Plant(airframe, PlantConfig(board="paper", mount="free")).ms5611_prom()


def test_a_realistic_part_reads_within_its_accuracy(airframe):
    """Through its own PROM, a drawn part reads the true pressure within +-1.5 mbar and the board's
    temperature within +-0.8 degC (the datasheet's accuracy at 25 degC: the world's limits)."""
    for seed in range(1, 9):
        p = Plant(airframe, PlantConfig(board="gyro", mount="seat", seed=seed))
        p._P[K.P_MS_PSIG:K.P_MS_PSIG + 5] = 0.0
        p._P[K.P_MS_TSIG:K.P_MS_TSIG + 5] = 0.0
        p.advance(0.01)
        _, (d1, d2), _ = p.part_words()
        temp, pres = ms5611.compensate(d1, d2, p.ms5611_prom()[1:7])
        assert abs(pres - 101325.0) <= 150 + 1
        assert abs(temp - 100 * p._AUX[K.A_BOARD_T]) <= 80 + 1
