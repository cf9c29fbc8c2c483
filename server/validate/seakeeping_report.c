/*
 * seakeeping_report.c — figures, table, JSON, CSV and plot of a seakeeping run
 * (seakeeping_report.h). Spectra: Welch with segments of 2048 s (the peak periods of
 * spectral_analysis.h want long segments).
 */
#include "seakeeping_report.h"

#include <errno.h>
#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "shipsim/scalar_math.h"
#include "shipsim/waves.h"
#include "spectral_analysis.h"

#define SEGMENT_SECONDS 2048.0

static size_t segment_of(const shipsim_seakeeping_records *r)
{
  return (size_t)(SEGMENT_SECONDS / r->dt);
}

static void stats(const shipsim_seakeeping_records *r, int series, shipsim_record_stats *out)
{
  shipsim_record_analyse(r->series[series], r->count, r->dt, segment_of(r), out);
}

void shipsim_seakeeping_figures_compute(const shipsim_seakeeping_case *c,
                                        const shipsim_seakeeping_records *r,
                                        shipsim_seakeeping_figures *f)
{
  memset(f, 0, sizeof *f);
  shipsim_record_stats s;
  stats(r, SHIPSIM_RECORD_PROBE, &s);
  f->hs = (c->sea.spectrum == SHIPSIM_SPECTRUM_REGULAR ? 2.0 * sqrt(2.0) : 4.0) * s.sigma;
  f->tp = s.peak_period;
  stats(r, SHIPSIM_RECORD_ENCOUNTER, &s);
  f->tp_encounter = s.peak_period;
  stats(r, SHIPSIM_RECORD_HEAVE, &s);
  f->heave_sig = s.significant;
  f->heave_max = s.max_abs;
  f->heave_period = s.peak_period;
  stats(r, SHIPSIM_RECORD_ROLL, &s);
  f->roll_sig = s.significant;
  f->roll_max = s.max_abs;
  f->roll_mean = s.mean;
  f->roll_period = s.peak_period;
  stats(r, SHIPSIM_RECORD_PITCH, &s);
  f->pitch_sig = s.significant;
  f->pitch_max = s.max_abs;
  f->pitch_period = s.peak_period;
  for (int k = 0; k < 3; k++) {
    stats(r, SHIPSIM_RECORD_ACCEL_X + k, &s);
    f->accel_sig[k] = s.significant;
    f->accel_max[k] = s.max_abs;
  }
  for (int k = 0; k < 2; k++) {
    stats(r, SHIPSIM_RECORD_DRIFT_X + k, &s);
    f->drift_mean[k] = s.mean;
  }
}

void shipsim_seakeeping_print_table(FILE *out, const char *vessel_name,
                                    const shipsim_seakeeping_case *c,
                                    const shipsim_seakeeping_figures *f)
{
  fprintf(out, "seakeeping: %s at %.1f kn, %s sea Hs %.2f m Tp %.2f s from %.0f deg off the bow%s\n",
          vessel_name, c->speed / 0.514444, shipsim_wave_spectrum_name(c->sea.spectrum), c->sea.hs, c->sea.tp,
          c->wave_dir_deg, c->sea.spreading_s > 0.0 ? " (short-crested)" : "");
  fprintf(out, "  %.0f s recorded, seed %llu\n", c->duration, (unsigned long long)c->seed);
  fprintf(out, "  wave probe      Hs %.3f m   Tp %.2f s   (at the vessel: Tp %.2f s, encounter)\n",
          f->hs, f->tp, f->tp_encounter);
  fprintf(out, "  %-8s %12s %12s %14s\n", "", "significant", "largest", "peak period");
  fprintf(out, "  %-8s %10.3f m %10.3f m %12.2f s\n", "heave", f->heave_sig, f->heave_max,
          f->heave_period);
  fprintf(out, "  %-8s %8.3f deg %8.3f deg %12.2f s   (mean heel %.2f deg)\n", "roll",
          f->roll_sig / SHIPSIM_DEG, f->roll_max / SHIPSIM_DEG, f->roll_period,
          f->roll_mean / SHIPSIM_DEG);
  fprintf(out, "  %-8s %8.3f deg %8.3f deg %12.2f s\n", "pitch", f->pitch_sig / SHIPSIM_DEG,
          f->pitch_max / SHIPSIM_DEG, f->pitch_period);
  fprintf(out, "  acceleration at [%.1f, %.1f, %.1f] m: significant x %.3f y %.3f z %.3f m/s^2, "
          "largest z %.3f m/s^2\n", c->point[0], c->point[1], c->point[2], f->accel_sig[0],
          f->accel_sig[1], f->accel_sig[2], f->accel_max[2]);
  fprintf(out, "  mean wave drift: surge %.3g N, sway %.3g N\n", f->drift_mean[0],
          f->drift_mean[1]);
}

static json_t *vector3(const double v[3])
{
  return json_pack("{s:f, s:f, s:f}", "x", v[0], "y", v[1], "z", v[2]);
}

int shipsim_seakeeping_print_json(FILE *out, const char *vessel_name,
                                  const shipsim_seakeeping_case *c,
                                  const shipsim_seakeeping_figures *f)
{
  json_t *o = json_object();
  if (o == NULL)
    return -1;
  json_object_set_new(o, "vessel", json_string(vessel_name));
  json_object_set_new(o, "speed_kn", json_real(c->speed / 0.514444));
  json_object_set_new(o, "wave_dir_deg", json_real(c->wave_dir_deg));
  json_object_set_new(o, "spectrum", json_string(shipsim_wave_spectrum_name(c->sea.spectrum)));
  json_object_set_new(o, "hs_requested_m", json_real(c->sea.hs));
  json_object_set_new(o, "tp_requested_s", json_real(c->sea.tp));
  json_object_set_new(o, "spreading_s",
                      c->sea.spreading_s > 0.0 ? json_real(c->sea.spreading_s) : json_null());
  json_object_set_new(o, "duration_s", json_real(c->duration));
  json_object_set_new(o, "seed", json_integer((json_int_t)c->seed));
  json_object_set_new(o, "hs_m", json_real(f->hs));
  json_object_set_new(o, "tp_s", json_real(f->tp));
  json_object_set_new(o, "tp_encounter_s", json_real(f->tp_encounter));
  json_object_set_new(o, "heave_sig_m", json_real(f->heave_sig));
  json_object_set_new(o, "roll_sig_deg", json_real(f->roll_sig / SHIPSIM_DEG));
  json_object_set_new(o, "pitch_sig_deg", json_real(f->pitch_sig / SHIPSIM_DEG));
  json_object_set_new(o, "heave_max_m", json_real(f->heave_max));
  json_object_set_new(o, "roll_max_deg", json_real(f->roll_max / SHIPSIM_DEG));
  json_object_set_new(o, "pitch_max_deg", json_real(f->pitch_max / SHIPSIM_DEG));
  json_object_set_new(o, "roll_mean_deg", json_real(f->roll_mean / SHIPSIM_DEG));
  json_object_set_new(o, "heave_peak_period_s", json_real(f->heave_period));
  json_object_set_new(o, "roll_peak_period_s", json_real(f->roll_period));
  json_object_set_new(o, "pitch_peak_period_s", json_real(f->pitch_period));
  json_object_set_new(o, "point_m", json_pack("[f, f, f]", c->point[0], c->point[1], c->point[2]));
  json_object_set_new(o, "accel_sig_m_s2", vector3(f->accel_sig));
  json_object_set_new(o, "accel_max_m_s2", vector3(f->accel_max));
  json_object_set_new(o, "mean_drift_n", json_pack("[f, f]", f->drift_mean[0], f->drift_mean[1]));
  int rc = json_dumpf(o, out, JSON_REAL_PRECISION(6));
  fputc('\n', out);
  json_decref(o);
  return rc;
}

int shipsim_seakeeping_write_csv(const char *path, const shipsim_seakeeping_records *r)
{
  FILE *f = fopen(path, "w");
  if (f == NULL)
    return -1;
  for (int k = 0; k < SHIPSIM_RECORD_COUNT; k++)
    fprintf(f, "%s%s", k > 0 ? "," : "", shipsim_seakeeping_record_names[k]);
  fputc('\n', f);
  for (size_t i = 0; i < r->count; i++)
    for (int k = 0; k < SHIPSIM_RECORD_COUNT; k++)
      fprintf(f, "%.9g%c", r->series[k][i], k + 1 < SHIPSIM_RECORD_COUNT ? ',' : '\n');
  return fclose(f) == 0 ? 0 : -1;
}

/* A temporary data file for gnuplot; the name goes into `name`. */
static FILE *temporary(char *name, size_t size)
{
  const char *dir = getenv("TMPDIR");
  snprintf(name, size, "%s/shipsim-plot-XXXXXX", dir != NULL && dir[0] != '\0' ? dir : "/tmp");
  int fd = mkstemp(name);
  return fd >= 0 ? fdopen(fd, "w") : NULL;
}

int shipsim_seakeeping_plot(const char *path, const char *title,
                            const shipsim_seakeeping_records *r)
{
  static const int shown[4] = {SHIPSIM_RECORD_PROBE, SHIPSIM_RECORD_HEAVE, SHIPSIM_RECORD_ROLL,
                               SHIPSIM_RECORD_PITCH};
  static const double scale[4] = {1.0, 1.0, 180.0 / SHIPSIM_PI, 180.0 / SHIPSIM_PI};
  char series_name[512] = "", spectra_name[512] = "";
  FILE *series = temporary(series_name, sizeof series_name);
  FILE *spectra = temporary(spectra_name, sizeof spectra_name);
  int rc = -1;
  if (series == NULL || spectra == NULL)
    goto out;
  const double shown_seconds = 600.0;
  for (size_t i = 0; i < r->count && r->series[0][i] - r->series[0][0] <= shown_seconds; i++) {
    fprintf(series, "%.3f", r->series[0][i]);
    for (int k = 0; k < 4; k++)
      fprintf(series, " %.6g", scale[k] * r->series[shown[k]][i]);
    fputc('\n', series);
  }
  shipsim_spectrum_estimate s[4];
  memset(s, 0, sizeof s);
  bool ok = true;
  for (int k = 0; k < 4; k++)
    ok = ok && shipsim_spectrum_welch(r->series[shown[k]], r->count, r->dt, segment_of(r), &s[k]) == 0;
  for (size_t j = 1; ok && j < s[0].count && (double)j * s[0].d_omega <= 3.0; j++) {
    fprintf(spectra, "%.5f", (double)j * s[0].d_omega);
    for (int k = 0; k < 4; k++)
      fprintf(spectra, " %.6g", scale[k] * scale[k] * s[k].density[j]);
    fputc('\n', spectra);
  }
  for (int k = 0; k < 4; k++)
    shipsim_spectrum_free(&s[k]);
  fclose(series);
  fclose(spectra);
  series = spectra = NULL;
  if (!ok) {
    fprintf(stderr, "shipsim-validate: the record is too short for spectra\n");
    goto out;
  }
  FILE *gp = popen("gnuplot", "w");
  if (gp == NULL) {
    fprintf(stderr, "shipsim-validate: cannot run gnuplot: %s\n", strerror(errno));
    goto out;
  }
  fprintf(gp,
          "set terminal pngcairo size 1400,1000 noenhanced\n"
          "set output '%s'\n"
          "set multiplot layout 2,1 title '%s'\n"
          "set grid\nset xlabel 'time (s)'\nset ylabel 'm, deg'\n"
          "plot '%s' u 1:2 w l t 'wave probe (m)', '' u 1:3 w l t 'heave, down (m)', "
          "'' u 1:4 w l t 'roll (deg)', '' u 1:5 w l t 'pitch (deg)'\n"
          "set xlabel 'frequency (rad/s)'\nset ylabel 'spectral density (unit^2 s/rad)'\n"
          "set logscale y\nset yrange [1e-5:*]\n"
          "plot '%s' u 1:2 w l t 'wave probe', '' u 1:3 w l t 'heave', "
          "'' u 1:4 w l t 'roll (deg^2 s)', '' u 1:5 w l t 'pitch (deg^2 s)'\n"
          "unset multiplot\n",
          path, title, series_name, spectra_name);
  rc = pclose(gp) == 0 ? 0 : -1;
  if (rc != 0)
    fprintf(stderr, "shipsim-validate: gnuplot failed writing %s\n", path);
out:
  if (series != NULL)
    fclose(series);
  if (spectra != NULL)
    fclose(spectra);
  if (series_name[0] != '\0')
    unlink(series_name);
  if (spectra_name[0] != '\0')
    unlink(spectra_name);
  return rc;
}
