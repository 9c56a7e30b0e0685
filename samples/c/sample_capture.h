/* Headless captures for the C sample scenes: frames rendered by the library (swWorld_RenderImage,
 * through its own EGL context) written as PNG files, an MP4 made from them where ffmpeg is on the
 * PATH, and a progress bar while it runs. Header only; C99 with POSIX, and zlib for the PNGs.
 * Included by sample_common.h (it uses sample_vec3 from there).
 *
 * Options (parsed by sample_parse_extra in sample_common.h):
 *   --capture DIR      write frames to DIR/frame_NNNN.png (DIR is created)
 *   --size WxH         image size (default 1280x720)
 *   --capture-every N  every Nth frame (default: about 24 pictures over the run)
 *   --no-mp4           skip the MP4 even where ffmpeg exists
 */
#ifndef SANDWATER_SAMPLE_CAPTURE_H
#define SANDWATER_SAMPLE_CAPTURE_H

#include <sandwater/sandwater.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <zlib.h>

typedef struct SampleCapture {
    const char* dir;   /* NULL: no capture */
    uint32_t width, height;
    int every;         /* 0: chosen from the frame count */
    int mp4;           /* 1 unless --no-mp4 */
    int autoCamera;    /* 1: framed on the particles at the first picture; a scene may set camera and 0 */
    swCamera camera;
    /* filled while running */
    int written;
    double renderMs;   /* total rendering time, ms */
    uint8_t* pixels;
} SampleCapture;

static inline void sample_capture_defaults(SampleCapture* c)
{
    memset(c, 0, sizeof *c);
    c->width = 1280;
    c->height = 720;
    c->mp4 = 1;
    c->autoCamera = 1;
}

/* Takes one capture option at argv[*i]; returns 0 if it is not one. Exits 2 on a malformed value. */
static inline int sample_capture_option(SampleCapture* c, int argc, char** argv, int* i)
{
    const char* a = argv[*i];
    if (strcmp(a, "--capture") == 0 && *i + 1 < argc) {
        c->dir = argv[++*i];
        return 1;
    }
    if (strcmp(a, "--size") == 0 && *i + 1 < argc) {
        unsigned w = 0, h = 0;
        if (sscanf(argv[++*i], "%ux%u", &w, &h) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192) {
            fprintf(stderr, "error: --size wants WxH, each in [16, 8192], e.g. 1280x720\n");
            exit(2);
        }
        c->width = w;
        c->height = h;
        return 1;
    }
    if (strcmp(a, "--capture-every") == 0 && *i + 1 < argc) {
        c->every = atoi(argv[++*i]);
        if (c->every < 1) {
            fprintf(stderr, "error: --capture-every wants a frame count >= 1\n");
            exit(2);
        }
        return 1;
    }
    if (strcmp(a, "--no-mp4") == 0) {
        c->mp4 = 0;
        return 1;
    }
    return 0;
}

/* ---------------------------------------------------------------- PNG */

static inline void sample_png_u32(uint8_t* p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

static inline int sample_png_chunk(FILE* f, const char* type, const uint8_t* data, uint32_t size)
{
    uint8_t head[8], tail[4];
    uLong crc = crc32(0L, (const Bytef*)type, 4);
    if (size) crc = crc32(crc, data, size);
    sample_png_u32(head, size);
    memcpy(head + 4, type, 4);
    sample_png_u32(tail, (uint32_t)crc);
    return fwrite(head, 1, 8, f) == 8 && (size == 0 || fwrite(data, 1, size, f) == size) && fwrite(tail, 1, 4, f) == 4;
}

/* Writes 8-bit RGBA pixels (top row first) as a PNG; each row filtered "up". Returns 0 on failure. */
static inline int sample_write_png(const char* path, const uint8_t* rgba, uint32_t width, uint32_t height)
{
    const size_t stride = (size_t)width * 4, rawSize = (stride + 1) * height;
    uint8_t* raw = (uint8_t*)malloc(rawSize);
    uLongf packedSize = compressBound((uLong)rawSize);
    uint8_t* packed = (uint8_t*)malloc(packedSize);
    uint8_t ihdr[13];
    static const uint8_t signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    FILE* f;
    uint32_t y;
    size_t x;
    int ok = 0;
    if (!raw || !packed) goto done;
    for (y = 0; y < height; ++y) {
        uint8_t* row = raw + (stride + 1) * y;
        const uint8_t* src = rgba + stride * y;
        row[0] = y == 0 ? 0 : 2; /* none for the first row, then "up" */
        for (x = 0; x < stride; ++x) row[1 + x] = (uint8_t)(src[x] - (y == 0 ? 0 : src[x - stride]));
    }
    if (compress2(packed, &packedSize, raw, (uLong)rawSize, 6) != Z_OK) goto done;
    sample_png_u32(ihdr, width);
    sample_png_u32(ihdr + 4, height);
    ihdr[8] = 8;  /* bit depth */
    ihdr[9] = 6;  /* RGBA */
    ihdr[10] = ihdr[11] = ihdr[12] = 0;
    f = fopen(path, "wb");
    if (!f) goto done;
    ok = fwrite(signature, 1, 8, f) == 8 && sample_png_chunk(f, "IHDR", ihdr, 13) &&
         sample_png_chunk(f, "IDAT", packed, (uint32_t)packedSize) && sample_png_chunk(f, "IEND", NULL, 0);
    ok = fclose(f) == 0 && ok;
done:
    free(raw);
    free(packed);
    return ok;
}

/* ---------------------------------------------------------------- capturing */

static inline int sample_capture_start(SampleCapture* c, int frames)
{
    char path[4096];
    size_t k, len;
    if (!c->dir) return 1;
    len = strlen(c->dir);
    if (len == 0 || len >= sizeof path) {
        fprintf(stderr, "error: the capture folder name is empty or too long\n");
        return 0;
    }
    memcpy(path, c->dir, len + 1);
    for (k = 1; k <= len; ++k) { /* every parent first, as mkdir -p */
        if (path[k] != '/' && path[k] != '\0') continue;
        path[k] = '\0';
        if (mkdir(path, 0777) != 0 && errno != EEXIST) {
            fprintf(stderr, "error: cannot create the capture folder %s: %s\n", path, strerror(errno));
            return 0;
        }
        path[k] = k < len ? '/' : '\0';
    }
    if (c->every == 0) c->every = frames > 24 ? (frames + 23) / 24 : 1;
    c->pixels = (uint8_t*)malloc((size_t)c->width * c->height * 4);
    if (!c->pixels) {
        fprintf(stderr, "error: no memory for a %ux%u image\n", (unsigned)c->width, (unsigned)c->height);
        return 0;
    }
    return 1;
}

/* A camera that frames the particles as they are now (not the whole domain, which is mostly empty
 * air in these scenes): the box around the particles, at least half as tall as it is wide so that
 * a stream poured from above shows, seen from the front and above with a 40 degree field of view. */
static inline swCamera sample_content_camera(swWorldId w, float aspect)
{
    swCamera cam;
    swBufferView v;
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f}, centre[3], radius = 0.0f, dist;
    const float dir[3] = {0.0f, 0.5f, 0.866f}; /* 30 degrees above the horizon, from +z */
    uint32_t i;
    int a;
    if (swWorld_GetAutoCamera(w, aspect, &cam) != SW_OK) return cam;
    if (swWorld_MapBuffer(w, SW_BUFFER_POSITIONS, &v) != SW_OK) return cam;
    for (i = 0; i < v.count; ++i) {
        const float* x = (const float*)((const char*)v.data + (size_t)i * v.stride);
        for (a = 0; a < 3; ++a) {
            if (x[a] < lo[a]) lo[a] = x[a];
            if (x[a] > hi[a]) hi[a] = x[a];
        }
    }
    swWorld_UnmapBuffer(w, SW_BUFFER_POSITIONS);
    if (v.count == 0) return cam;
    {
        const float wide = hi[0] - lo[0] > hi[2] - lo[2] ? hi[0] - lo[0] : hi[2] - lo[2];
        if (hi[1] - lo[1] < 0.5f * wide) hi[1] = lo[1] + 0.5f * wide;
    }
    for (a = 0; a < 3; ++a) {
        centre[a] = 0.5f * (lo[a] + hi[a]);
        radius += 0.25f * (hi[a] - lo[a]) * (hi[a] - lo[a]);
    }
    radius = sqrtf(radius) + 0.02f;
    /* far enough that the bounding sphere fits the narrower of the two fields of view */
    dist = radius / sinf(0.5f * 40.0f * 3.14159265f / 180.0f) / (aspect < 1.0f ? aspect : 1.0f) * 0.85f;
    cam.target = sample_vec3(centre[0], centre[1] - 0.1f * radius, centre[2]);
    cam.eye = sample_vec3(centre[0] + dir[0] * dist, centre[1] + dir[1] * dist, centre[2] + dir[2] * dist);
    cam.up = sample_vec3(0.0f, 1.0f, 0.0f);
    cam.fovYDegrees = 40.0f;
    return cam;
}

/* Renders and writes the frame if it is one to capture. Returns 0 (and says why) on failure. */
static inline int sample_capture_frame(SampleCapture* c, swWorldId w, int frame, int lastFrame, double (*now)(void))
{
    swRenderDef def;
    char path[4096];
    double t0;
    swResult r;
    if (!c->dir || (frame % c->every != 0 && frame != lastFrame)) return 1;
    def = swDefaultRenderDef();
    if (c->autoCamera) { /* framed on the first picture and kept, so the video does not jitter */
        c->camera = sample_content_camera(w, (float)c->width / (float)c->height);
        c->autoCamera = 0;
    }
    def.autoCamera = 0;
    def.camera = c->camera;
    t0 = now();
    r = swWorld_RenderImage(w, &def, c->width, c->height, c->pixels);
    c->renderMs += now() - t0;
    if (r != SW_OK) {
        fprintf(stderr, "\nerror: rendering frame %d: %s: %s\n", frame, swResultName(r), swGetLastError());
        return 0;
    }
    snprintf(path, sizeof path, "%s/frame_%04d.png", c->dir, frame);
    if (!sample_write_png(path, c->pixels, c->width, c->height)) {
        fprintf(stderr, "\nerror: cannot write %s\n", path);
        return 0;
    }
    ++c->written;
    return 1;
}

/* A progress bar on stderr: "[#####.....] 120/240 frames". */
static inline void sample_progress(int frame, int frames, double msPerFrame)
{
    const int width = 30;
    const int done = frames > 0 ? frame * width / frames : width;
    int k;
    fprintf(stderr, "\r  [");
    for (k = 0; k < width; ++k) fputc(k < done ? '#' : '.', stderr);
    fprintf(stderr, "] %d/%d frames, %.0f ms/frame", frame, frames, msPerFrame);
    if (frame >= frames) fputc('\n', stderr);
    fflush(stderr);
}

static inline int sample_have_ffmpeg(void)
{
    return system("command -v ffmpeg >/dev/null 2>&1") == 0;
}

/* The capture's closing lines, and the MP4 where ffmpeg exists. */
static inline void sample_capture_finish(SampleCapture* c, const char* scene, int frames, double simMs)
{
    if (!c->dir) return;
    printf("  capture       %d frames of %ux%u in %s/frame_NNNN.png (every %d frames)\n", c->written,
           (unsigned)c->width, (unsigned)c->height, c->dir, c->every);
    printf("                simulation %.1f ms per frame, rendering %.1f ms per picture\n",
           frames > 0 ? simMs / frames : 0.0, c->written > 0 ? c->renderMs / c->written : 0.0);
    if (c->mp4 && c->written > 1) {
        if (sample_have_ffmpeg()) {
            char cmd[8192];
            int fps = 60 / c->every;
            if (fps < 1) fps = 1;
            snprintf(cmd, sizeof cmd,
                     "ffmpeg -loglevel error -y -framerate %d -pattern_type glob -i '%s/frame_*.png' "
                     "-pix_fmt yuv420p -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' '%s/%s.mp4'",
                     fps, c->dir, c->dir, scene);
            if (system(cmd) == 0) printf("                video %s/%s.mp4\n", c->dir, scene);
            else printf("                video: ffmpeg failed (command: %s)\n", cmd);
        } else {
            printf("                video: ffmpeg is not on the PATH, so no MP4 (the PNG frames are there)\n");
        }
    }
    free(c->pixels);
    c->pixels = NULL;
}

#endif /* SANDWATER_SAMPLE_CAPTURE_H */
