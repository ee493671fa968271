// spaplan's headless AMASE launcher: loads a scenario, flies it for a bounded
// simulated time and saves AMASE's message record (every AirVehicleState with
// its time), the file `--output` of AMASE's ConstructiveControl writes.
//
//   java -Djava.awt.headless=true -cp CLASSES:JARS SpaplanAmaseRun \
//     --scenario S.xml --output record.xml --duration 600 --work DIR
//     [--publish-rate 2] [--port N --rate R]
//
// Why not AMASE's own headless launcher (config/amase_headless):
// - its ConstructiveControl starts the timer while ScenarioManager's reset
//   still runs on another thread (avtas.app.Timer.reset sets `pause` from a
//   thread it spawns), so a run can stop for good at "resetting". Here the
//   timer is started only after every such thread has finished;
// - its EntityNetworkModule opens fixed ports per vehicle (9100, 9400, ...),
//   so two runs on one machine collide. The config written here has none.
//
// Without --port the simulation steps as fast as it can on this thread
// (avtas.app.Timer.runDirectly: same input, same record). With --port it
// opens AMASE's TcpServer on that port (0: a free one, written to
// DIR/port after 3 s of simulation) and runs at R times real time, for a
// planner on the LMCP bus.
// Exit codes: 0 done, 2 bad arguments, 4 AMASE failed to start.
import avtas.amase.scenario.ScenarioOutput;
import avtas.amase.util.SimTimer;
import avtas.app.AppEventManager;
import avtas.app.Context;
import avtas.app.SettingsManager;
import avtas.app.Timer;
import avtas.xml.Element;
import avtas.xml.XmlReader;
import java.io.File;
import java.io.IOException;
import java.net.ServerSocket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.HashMap;
import java.util.Map;

public class SpaplanAmaseRun {

    static void usage(String why) {
        System.err.println("SpaplanAmaseRun: " + why);
        System.err.println("usage: SpaplanAmaseRun --scenario S.xml --output OUT.xml --duration SECONDS --work DIR"
                + " [--publish-rate HZ] [--port N --rate R]");
        System.exit(2);
    }

    static double positive(Map<String, String> a, String key, double fallback) {
        String v = a.get(key);
        if (v == null) {
            return fallback;
        }
        try {
            double d = Double.parseDouble(v);
            if (!(d > 0) || Double.isInfinite(d)) {
                usage(key + " expects a positive number, got \"" + v + "\"");
            }
            return d;
        } catch (NumberFormatException e) {
            usage(key + " expects a number, got \"" + v + "\"");
        }
        return fallback;
    }

    static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0)) {
            return s.getLocalPort();
        }
    }

    // The plugins of AMASE's headless set that fly and record a scenario.
    static String plugins(double publishRate, int port) {
        StringBuilder b = new StringBuilder();
        b.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Plugins>\n");
        b.append("  <Plugin Class=\"avtas.amase.scenario.ScenarioManager\"/>\n");
        b.append("  <Plugin Class=\"avtas.amase.util.SimTimer\">\n");
        b.append("    <FrameRate>30</FrameRate>\n");
        b.append("    <PublishRate>").append(publishRate).append("</PublishRate>\n");
        b.append("  </Plugin>\n");
        b.append("  <Plugin Class=\"avtas.amase.entity.EntityControl\"/>\n");
        b.append("  <Plugin Class=\"avtas.amase.scenario.ScenarioOutput\"/>\n");
        if (port >= 0) {
            b.append("  <Plugin Class=\"avtas.amase.network.TcpServer\">\n");
            b.append("    <TCPServer Port=\"").append(port).append("\"/>\n");
            b.append("  </Plugin>\n");
        }
        b.append("</Plugins>\n");
        return b.toString();
    }

    // The aircraft modules of config/amase_headless without EntityNetworkModule.
    static String entityControl() {
        String[] modules = {"KinematicFlight", "CameraManager", "GimbalManager", "WaypointFollower", "LoiterControl",
            "FlightDirector", "TrackControl"};
        StringBuilder b = new StringBuilder();
        b.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<EntityControl>\n  <DefaultAircraft>\n");
        for (String m : modules) {
            b.append("    <Module Class=\"avtas.amase.entity.modules.").append(m).append("\"/>\n");
        }
        b.append("  </DefaultAircraft>\n  <DefaultEntity>\n");
        b.append("    <Module Class=\"avtas.amase.entity.modules.EntityPathFollower\"/>\n");
        b.append("  </DefaultEntity>\n</EntityControl>\n");
        return b.toString();
    }

    // Timer.reset and Timer.pause do their work on threads of anonymous
    // classes of avtas.app.Timer; wait until none is alive.
    static void waitForTimerThreads() throws InterruptedException {
        for (int round = 0; round < 1000; round++) {
            boolean busy = false;
            for (Thread t : Thread.getAllStackTraces().keySet()) {
                String name = t.getClass().getName();
                if (t.isAlive() && name.startsWith("avtas.app.Timer$") && !name.equals("avtas.app.Timer$Updater")) {
                    busy = true;
                }
            }
            if (!busy) {
                return;
            }
            Thread.sleep(5);
        }
        throw new IllegalStateException("AMASE's timer threads did not finish within 5 s");
    }

    public static void main(String[] args) throws Exception {
        Map<String, String> a = new HashMap<>();
        for (int i = 0; i < args.length; i++) {
            if (!args[i].startsWith("--") || i + 1 >= args.length) {
                usage("unexpected argument \"" + args[i] + "\"");
            }
            a.put(args[i], args[++i]);
        }
        for (String key : a.keySet()) {
            if (!key.matches("--(scenario|output|duration|work|publish-rate|port|rate)")) {
                usage("unknown option " + key);
            }
        }
        if (!a.containsKey("--scenario") || !a.containsKey("--output") || !a.containsKey("--duration")
                || !a.containsKey("--work")) {
            usage("--scenario, --output, --duration and --work are required");
        }
        File scenario = new File(a.get("--scenario"));
        if (!scenario.isFile()) {
            usage("no scenario file " + scenario);
        }
        double duration = positive(a, "--duration", 1);
        double publishRate = positive(a, "--publish-rate", 2);
        int port = -1;
        if (a.containsKey("--port")) {
            try {
                port = Integer.parseInt(a.get("--port"));
            } catch (NumberFormatException e) {
                usage("--port expects a port number, got \"" + a.get("--port") + "\"");
            }
            if (port < 0 || port > 65535) {
                usage("--port expects 0..65535, got " + port);
            }
            if (port == 0) {
                port = freePort();
            }
        }
        File work = new File(a.get("--work"));
        File config = new File(work, "amase-config");
        config.mkdirs();
        Files.write(new File(config, "Plugins.xml").toPath(), plugins(publishRate, port).getBytes(StandardCharsets.UTF_8));
        Files.write(new File(config, "EntityControl.xml").toPath(), entityControl().getBytes(StandardCharsets.UTF_8));

        // What avtas.app.Application.createApplication does, without its splash
        // screen and error dialogs (both need a display): loads the plugins;
        // ScenarioManager reads --scenario and resets the timer.
        Context context = Context.getDefaultContext();
        try {
            SettingsManager.setSettingsDirectory(config.getAbsolutePath());
            context.addObject(AppEventManager.getDefaultEventManager());
            Element pluginXml = XmlReader.readDocument(new File(config, "Plugins.xml"));
            context.initialize(pluginXml, new String[]{"--scenario", scenario.getPath()});
        } catch (Exception e) {
            System.err.println("SpaplanAmaseRun: AMASE did not start");
            e.printStackTrace();
            System.exit(4);
        }
        waitForTimerThreads();
        Object[] outputs = context.getObjects(ScenarioOutput.class.getName());
        if (outputs.length != 1) {
            System.err.println("SpaplanAmaseRun: no ScenarioOutput plugin");
            System.exit(4);
        }
        double start = Timer.getDefaultTimer().getTime();
        double end = start + duration;
        if (port < 0) {
            SimTimer.go(end);
        } else {
            SimTimer.setRealtimeMultiple(positive(a, "--rate", 1));
            SimTimer.go();
            // Announced only after 3 s of simulation, when every vehicle has
            // published its first states (at 1.4 s in firefight): the
            // TcpServer listens from the plugins' start, but commands that
            // arrive before a vehicle's first state may be lost (seen: a plan
            // that reached AMASE at 1.01 s was flown by none or one of the
            // four vehicles; the others kept CurrentCommand 0).
            while (SimTimer.getTime() < start + 3) {
                Thread.sleep(1);
            }
            Files.write(new File(work, "port").toPath(), (port + "\n").getBytes(StandardCharsets.UTF_8));
            while (SimTimer.getTime() < end) {
                Thread.sleep(10);
            }
            SimTimer.pause();
        }
        waitForTimerThreads();
        ((ScenarioOutput) outputs[0]).save(new File(a.get("--output")), false);
        System.out.println("SpaplanAmaseRun: flew " + (SimTimer.getTime() - start) + " s; record in " + a.get("--output"));
        System.exit(0);
    }
}
