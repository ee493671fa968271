// The other side of the byte-for-byte test of spaplan's LMCP codec
// (test_lmcp_java.cpp): AMASE's own LMCP library (lmcplib.jar) packs and
// unpacks the same messages.
//
//   java LmcpJava pack DIR NAME...   for each type NAME (afrl.impact.X, or X
//                                    for afrl.cmasi.X), an object with
//                                    every field set (deterministic values,
//                                    arrays of two items, subtypes in
//                                    polymorphic fields): DIR/NAME.bin (the
//                                    frame packMessage writes on TCP) and
//                                    DIR/NAME.xml (its toXML)
//   java LmcpJava check FILE...      reads each FILE (frames written by
//                                    spaplan) with lmcplib, writes its toXML
//                                    to FILE.xml, packs it again and fails
//                                    unless the bytes are the same
import avtas.lmcp.LMCPFactory;
import avtas.lmcp.LMCPObject;
import java.io.ByteArrayInputStream;
import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.lang.reflect.ParameterizedType;
import java.lang.reflect.Type;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

public class LmcpJava {
  private static int counter = 0;
  // The CMASI uint32 fields.
  private static final List<String> UINT32 =
      Arrays.asList("VideoStreamHorizontalResolution", "VideoStreamVerticalResolution", "Cycles");

  // Concrete stand-ins for the base classes that fields declare, so decoding
  // meets a subtype where the field names its base.
  private static Class<?> concrete(Class<?> c, int k) throws Exception {
    String n = c.getSimpleName();
    String[] pick = null;
    if (n.equals("AbstractGeometry")) pick = new String[] {"Polygon", "Circle", "Rectangle"};
    if (n.equals("PayloadConfiguration")) pick = new String[] {"CameraConfiguration", "GimbalConfiguration"};
    if (n.equals("PayloadState")) pick = new String[] {"CameraState", "GimbalState"};
    if (n.equals("VehicleAction")) pick = new String[] {"LoiterAction", "GimbalStareAction"};
    if (n.equals("AbstractZone")) pick = new String[] {"KeepOutZone"};
    if (pick == null) return c;
    return Class.forName("afrl.cmasi." + pick[k % pick.length]);
  }

  private static Object scalar(Class<?> t) throws Exception {
    int c = ++counter;
    if (t == long.class || t == Long.class) return (c % 3 == 0) ? (long) -c : 1000L + c * 7919L;
    if (t == int.class || t == Integer.class) return c * 3;
    if (t == short.class || t == Short.class) return (short) (c % 256);
    if (t == float.class || t == Float.class) return c + 0.25f + c * 1e-3f;
    if (t == double.class || t == Double.class) return c + 0.125 + c * 1e-9;
    if (t == boolean.class || t == Boolean.class) return c % 2 == 0;
    if (t == char.class || t == Character.class) return (char) ('a' + c % 26);
    if (t == String.class) return "s" + c;
    if (t.isEnum()) {
      Object[] v = t.getEnumConstants();
      return v[c % v.length];
    }
    return null;
  }

  private static Object make(Class<?> t, int depth) throws Exception {
    Object s = scalar(t);
    if (s != null) return s;
    Object o = concrete(t, counter++).getDeclaredConstructor().newInstance();
    fill(o, depth);
    return o;
  }

  @SuppressWarnings("unchecked")
  private static void fill(Object o, int depth) throws Exception {
    List<Class<?>> chain = new ArrayList<>();
    for (Class<?> c = o.getClass(); c != null && c != LMCPObject.class; c = c.getSuperclass()) chain.add(0, c);
    for (Class<?> c : chain) {
      for (Field f : c.getDeclaredFields()) {
        if (Modifier.isStatic(f.getModifiers())) continue;
        f.setAccessible(true);
        if (f.getType() == ArrayList.class) {
          Type item = ((ParameterizedType) f.getGenericType()).getActualTypeArguments()[0];
          ArrayList<Object> list = (ArrayList<Object>) f.get(o);
          int n = depth < 3 ? 2 : 0;
          for (int k = 0; k < n; ++k) list.add(make((Class<?>) item, depth + 1));
        } else if (UINT32.contains(f.getName())) {
          f.set(o, (long) (++counter) * 65537L);  // Java holds uint32 in a long: keep it in range
        } else if (depth < 4 || scalar(f.getType()) != null) {
          f.set(o, make(f.getType(), depth + 1));
        }
      }
    }
  }

  public static void main(String[] args) throws Exception {
    if (args.length >= 2 && args[0].equals("pack")) {
      Path dir = Path.of(args[1]);
      for (String name : Arrays.copyOfRange(args, 2, args.length)) {
        counter = name.length();  // values differ between types, the same on every run
        String cls = name.contains(".") ? name : "afrl.cmasi." + name;
        LMCPObject o = (LMCPObject) Class.forName(cls).getDeclaredConstructor().newInstance();
        fill(o, 0);
        Files.write(dir.resolve(name + ".bin"), LMCPFactory.packMessage(o, true));
        Files.writeString(dir.resolve(name + ".xml"), o.toXML(""));
      }
      return;
    }
    if (args.length >= 1 && args[0].equals("check")) {
      int bad = 0;
      for (String file : Arrays.copyOfRange(args, 1, args.length)) {
        byte[] ours = Files.readAllBytes(Path.of(file));
        byte[] msg = LMCPFactory.getMessageBytes(new ByteArrayInputStream(ours));
        LMCPObject o = LMCPFactory.getObject(msg);
        if (o == null) {
          System.err.println(file + ": lmcplib read no object");
          ++bad;
          continue;
        }
        Files.writeString(Path.of(file + ".xml"), o.toXML(""));
        byte[] again = LMCPFactory.packMessage(o, true);
        if (!Arrays.equals(again, ours)) {
          System.err.println(file + ": lmcplib packs " + o.getLMCPTypeName() + " as " + again.length + " bytes that differ from ours (" + ours.length + ")");
          ++bad;
        }
      }
      System.exit(bad == 0 ? 0 : 1);
    }
    System.err.println("usage: LmcpJava pack DIR NAME... | check FILE...");
    System.exit(2);
  }
}
